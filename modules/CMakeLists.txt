# SPDX-License-Identifier: MIT
add_library(rime STATIC)
add_library(rime::rime ALIAS rime)
set_target_properties(rime PROPERTIES EXPORT_NAME rime)
target_sources(rime
  PUBLIC FILE_SET CXX_MODULES BASE_DIRS ${CMAKE_CURRENT_SOURCE_DIR} FILES
    math/math.cppm
    kernel/kernel.cppm
    geometry/geometry.cppm
    particles/materials.cppm
    particles/particles.cppm
    neighbours/neighbours.cppm
    sph/sph.cppm
    fluid/state.cppm fluid/terms.cppm fluid/surface.cppm fluid/fluid.cppm
    thermal/fields.cppm thermal/conduction.cppm thermal/phase.cppm thermal/reference.cppm thermal/implicit.cppm thermal/thermal.cppm
    model/model.cppm
    scene/scene.cppm
    integrate/options.cppm integrate/scheme.cppm integrate/solver.cppm integrate/sweeps.cppm integrate/heat_steps.cppm integrate/flow_steps.cppm integrate/setup.cppm integrate/integrate.cppm
    observe/observe.cppm
    stepper/generator.cppm stepper/stepper.cppm
    cases/impact.cppm cases/parameters.cppm cases/cases.cppm
    io/io.cppm
    rime.cppm
  PRIVATE
    thermal/implicit.cpp
    integrate/solver_2d.cpp
    integrate/solver_3d.cpp
    stepper/simulate.cpp
    io/writer.cpp io/checkpoint.cpp io/case_file.cpp
)
# toml++ header-only, in the case-file reader's implementation unit only (Debian's CMake target forces the shared lib)
find_path(TOMLPP_INCLUDE_DIR toml++/toml.h REQUIRED)
target_include_directories(rime PRIVATE ${TOMLPP_INCLUDE_DIR})
target_link_libraries(rime PUBLIC rime_abi Eigen3::Eigen PRIVATE HDF5::HDF5 $<BUILD_INTERFACE:rime_warnings>)
# libFuzzer's coverage on what the case-file fuzzer reaches: the reader, toml++ in it and the parameter
# checks. Only there: across the whole library it made the sanitizer tests 3.8 times as slow (a restart
# test, one thread: 37.5 s against 10.0 s), and coverage is a code-generation flag, not one a BMI checks.
if(RIME_BUILD_FUZZ)
  set_source_files_properties(io/case_file.cpp io/io.cppm cases/impact.cppm cases/parameters.cppm cases/cases.cppm
                              PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
endif()

# The verification cases (`rime verify`, the tests): a library of their own, outside the umbrella.
add_library(rime_verify STATIC)
target_sources(rime_verify
  PUBLIC FILE_SET CXX_MODULES BASE_DIRS ${CMAKE_CURRENT_SOURCE_DIR} FILES verify/verify.cppm
  PRIVATE
    verify/fluid_cases.cpp verify/flow_cases.cpp verify/thermal_cases.cpp verify/stage_cases.cpp verify/wetting_cases.cpp
    verify/reference_tables.cpp verify/registry.cpp verify/signal.cpp
)
target_link_libraries(rime_verify PUBLIC rime PRIVATE $<BUILD_INTERFACE:rime_warnings>)
