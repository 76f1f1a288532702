# SPDX-License-Identifier: MIT
find_package(CLI11 REQUIRED)
find_path(TOMLPP_INCLUDE_DIR toml++/toml.h REQUIRED)  # header-only: Debian's CMake target forces the shared lib
# The case-file parser on its own, so the fuzz target (tests/fuzz) links exactly what the app runs.
add_library(rime_case_file STATIC case_file.cpp)
target_include_directories(rime_case_file PRIVATE ${TOMLPP_INCLUDE_DIR})
target_link_libraries(rime_case_file PUBLIC rime PRIVATE rime_warnings)
add_executable(rime_app main.cpp run_command.cpp sweep_command.cpp verify_command.cpp svg_plot.cpp)
set_target_properties(rime_app PROPERTIES OUTPUT_NAME rime)
target_link_libraries(rime_app PRIVATE rime rime_case_file fmt::fmt CLI11::CLI11 rime_warnings)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/scratch.cpp)  # a developer's local probe, never committed
  add_executable(rime_scratch scratch.cpp)
  target_link_libraries(rime_scratch PRIVATE rime fmt::fmt)
endif()
