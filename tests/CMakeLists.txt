# SPDX-License-Identifier: MIT
find_package(Catch2 3 REQUIRED)
include(Catch)

file(GLOB unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(rime_unit ${unit_sources})
target_link_libraries(rime_unit PRIVATE rime Catch2::Catch2WithMain HDF5::HDF5 rime_warnings)
catch_discover_tests(rime_unit ADD_TAGS_AS_LABELS WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  PROPERTIES ENVIRONMENT "RIME_DATA_DIR=${PROJECT_SOURCE_DIR}/data")

file(GLOB acceptance_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/acceptance/*.cpp)
if(acceptance_sources)
  add_executable(rime_acceptance ${acceptance_sources})
  target_link_libraries(rime_acceptance PRIVATE rime Catch2::Catch2WithMain rime_warnings)
  target_compile_definitions(rime_acceptance PRIVATE RIME_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  catch_discover_tests(rime_acceptance ADD_TAGS_AS_LABELS WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endif()

# Install into a scratch prefix, build tests/consumer against it with find_package(rime), run it.
add_test(NAME consumer_of_installed_package
  COMMAND ${CMAKE_COMMAND} -DBINARY_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -DCXX=${CMAKE_CXX_COMPILER} -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
set_tests_properties(consumer_of_installed_package PROPERTIES LABELS "install" TIMEOUT 600)

# SIGKILL / SIGTERM at a random step, then `rime run --resume`: output bitwise identical (h5diff).
if(RIME_BUILD_APPS)
  add_test(NAME restart_kill_and_resume
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/restart/kill_and_resume.sh $<TARGET_FILE:rime_app> ${CMAKE_CURRENT_BINARY_DIR}/kill_and_resume)
  set_tests_properties(restart_kill_and_resume PROPERTIES LABELS "restart" TIMEOUT 300)
endif()
