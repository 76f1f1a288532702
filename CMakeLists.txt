# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.28)   # >= 3.28: CMP0155, every C++20 source is scanned for modules
project(rime VERSION 0.1.0 DESCRIPTION "SPH droplet impact and freezing" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)          # one -std on every BMI and importer
option(RIME_BUILD_TESTS "Build the Catch2 tests" ON)
option(RIME_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(RIME_BUILD_APPS "Build the rime command-line app" ON)
option(RIME_MPI "Spread rime sweep's cases over MPI ranks (mpirun -n K rime sweep) where CMake finds MPI" ON)
option(RIME_BUILD_FUZZ "Build the libFuzzer target of the case-file parser (with libFuzzer coverage on the parser's sources)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(OpenMP REQUIRED COMPONENTS CXX)
if(RIME_MPI AND RIME_BUILD_APPS)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API from C++, not the deprecated C++ bindings
  find_package(MPI COMPONENTS CXX)  # optional: without it the app's sweeps run in one process
endif()

# Language flags (-fopenmp, -std) must match on every BMI and importer, so they ride on the lowest target.
add_library(rime_abi INTERFACE)
target_link_libraries(rime_abi INTERFACE OpenMP::OpenMP_CXX)
target_compile_features(rime_abi INTERFACE cxx_std_20)

# -march rides on rime_abi too. auto: x86-64-v3 (AVX2, FMA) where the compiler takes it and this machine
# runs it; the sweeps ran 14-19 % faster than at the x86-64 baseline (bench and Hu R/dx = 40, 2 cores).
set(RIME_ARCH "auto" CACHE STRING "-march of every target: auto, none, or a value such as native or x86-64-v2")
if(RIME_ARCH STREQUAL "auto")
  include(CheckCXXSourceRuns)
  set(CMAKE_REQUIRED_FLAGS -march=x86-64-v3)
  check_cxx_source_runs([[int main() {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") && __builtin_cpu_supports("bmi2") ? 0 : 1;
  }]] RIME_HOST_RUNS_X86_64_V3)
  unset(CMAKE_REQUIRED_FLAGS)
  if(RIME_HOST_RUNS_X86_64_V3)
    target_compile_options(rime_abi INTERFACE -march=x86-64-v3)
  endif()
elseif(NOT RIME_ARCH STREQUAL "none")
  target_compile_options(rime_abi INTERFACE -march=${RIME_ARCH})
endif()

add_library(rime_warnings INTERFACE)
target_compile_options(rime_warnings INTERFACE -Wall -Wextra -Wpedantic)

add_subdirectory(modules)
if(RIME_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(RIME_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RIME_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# Installed as a CMake package: find_package(rime) then `import rime;` (see tests/consumer).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS rime_abi rime EXPORT rimeTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  FILE_SET CXX_MODULES DESTINATION ${CMAKE_INSTALL_LIBDIR}/rime/modules)
install(EXPORT rimeTargets NAMESPACE rime:: FILE rimeTargets.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rime
  CXX_MODULES_DIRECTORY cxx-modules)
configure_package_config_file(cmake/rimeConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/rimeConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rime)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/rimeConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rimeConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/rimeConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rime)
if(RIME_BUILD_APPS)
  install(TARGETS rime_app RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
