# SPDX-License-Identifier: MIT
find_package(Catch2 3 REQUIRED)
include(Catch)

file(GLOB unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(rime_unit ${unit_sources})
target_link_libraries(rime_unit PRIVATE rime rime_verify Catch2::Catch2WithMain HDF5::HDF5 rime_warnings)
# Labels by Catch2 tag group (Catch2 3.7's catch_discover_tests has no ADD_TAGS_AS_LABELS): "unit" for
# the fast tests, "verification" for the model's verification cases; the asan preset runs "unit".
catch_discover_tests(rime_unit TEST_SPEC "~[verification]" WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  PROPERTIES LABELS unit ENVIRONMENT "RIME_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
catch_discover_tests(rime_unit TEST_SPEC "[verification]" WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  PROPERTIES LABELS verification ENVIRONMENT "RIME_DATA_DIR=${PROJECT_SOURCE_DIR}/data")

file(GLOB acceptance_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/acceptance/*.cpp)
if(acceptance_sources)
  add_executable(rime_acceptance ${acceptance_sources})
  target_link_libraries(rime_acceptance PRIVATE rime rime_verify Catch2::Catch2WithMain rime_warnings)
  target_compile_definitions(rime_acceptance PRIVATE RIME_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  catch_discover_tests(rime_acceptance WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} PROPERTIES LABELS acceptance)
endif()

# The app's case-file parser.
if(RIME_BUILD_APPS)
  add_executable(rime_app_tests app/test_case_file.cpp)
  target_link_libraries(rime_app_tests PRIVATE rime Catch2::Catch2WithMain rime_warnings)
  catch_discover_tests(rime_app_tests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} PROPERTIES LABELS unit)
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
  set_tests_properties(restart_kill_and_resume PROPERTIES LABELS "app-restart" TIMEOUT 300)
endif()

# A coarse 3-D impact through the app (--dimensions 3), into its heat stage.
if(RIME_BUILD_APPS)
  add_test(NAME app_run_3d COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/run_3d.sh $<TARGET_FILE:rime_app> ${CMAKE_CURRENT_BINARY_DIR}/run_3d)
  set_tests_properties(app_run_3d PROPERTIES LABELS "app" TIMEOUT 300)
endif()

# A spreading study without heat (--flow-only) ends with the flow stage.
if(RIME_BUILD_APPS)
  add_test(NAME app_run_flow_only COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/run_flow_only.sh $<TARGET_FILE:rime_app> ${CMAKE_CURRENT_BINARY_DIR}/run_flow_only)
  set_tests_properties(app_run_flow_only PROPERTIES LABELS "app" TIMEOUT 120)
  add_test(NAME app_run_case_sources COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/run_case_sources.sh $<TARGET_FILE:rime_app>
           ${CMAKE_CURRENT_BINARY_DIR}/run_case_sources ${PROJECT_SOURCE_DIR}/cases)
  set_tests_properties(app_run_case_sources PROPERTIES LABELS "app" TIMEOUT 120)
  add_test(NAME app_python_example COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/python_example.sh $<TARGET_FILE:rime_app>
           ${CMAKE_CURRENT_BINARY_DIR}/python_example ${PROJECT_SOURCE_DIR}/examples/python/read_run.py)
  set_tests_properties(app_python_example PROPERTIES LABELS "app" TIMEOUT 120)
  add_test(NAME app_python_plot COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/python_plot.sh $<TARGET_FILE:rime_app>
           ${CMAKE_CURRENT_BINARY_DIR}/python_plot ${PROJECT_SOURCE_DIR}/examples/python/plot_run.py)
  set_tests_properties(app_python_plot PROPERTIES LABELS "app" TIMEOUT 120)
  add_test(NAME app_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/cli.sh $<TARGET_FILE:rime_app> ${CMAKE_CURRENT_BINARY_DIR}/cli)
  set_tests_properties(app_cli PROPERTIES LABELS "app" TIMEOUT 120)
  add_test(NAME app_materials COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/materials.sh $<TARGET_FILE:rime_app> ${CMAKE_CURRENT_BINARY_DIR}/materials)
  # the asan preset runs it too ("sanitize"): the app's case file, its runs and its error paths
  set_tests_properties(app_materials PROPERTIES LABELS "app;sanitize" TIMEOUT 300)
  add_test(NAME app_sweep_variables COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/sweep_variables.sh $<TARGET_FILE:rime_app>
           ${CMAKE_CURRENT_BINARY_DIR}/sweep_variables)
  set_tests_properties(app_sweep_variables PROPERTIES LABELS "app" TIMEOUT 120)
  add_test(NAME app_sweep_file COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/sweep_file.sh $<TARGET_FILE:rime_app> ${CMAKE_CURRENT_BINARY_DIR}/sweep_file)
  set_tests_properties(app_sweep_file PROPERTIES LABELS "app" TIMEOUT 120)
  add_test(NAME app_sweep_resume COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/sweep_resume.sh $<TARGET_FILE:rime_app>
           ${CMAKE_CURRENT_BINARY_DIR}/sweep_resume)
  set_tests_properties(app_sweep_resume PROPERTIES LABELS "app" TIMEOUT 180)
  # two ranks on this machine against the serial sweep; the build has MPI where CMake found it
  if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
    add_test(NAME app_sweep_mpi COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/sweep_mpi.sh $<TARGET_FILE:rime_app> ${MPIEXEC_EXECUTABLE}
             ${CMAKE_CURRENT_BINARY_DIR}/sweep_mpi)
    set_tests_properties(app_sweep_mpi PROPERTIES LABELS "app;mpi" TIMEOUT 180)
  endif()
endif()

# Under ASan + UBSan (the asan preset, label "sanitize"): the verification cases at their CI resolution that
# take seconds there too, through the flow's pair loops and integrators, the wetting force, conduction, the
# phase change and the energy budget. The others take 26-340 s each there (the asan preset's ctest reports),
# and the app's runs through both stages are app_materials'.
if(RIME_BUILD_FUZZ)
  add_test(NAME verification_under_sanitizers COMMAND rime_unit
    "the predictor-corrector and the Verlet leapfrog are second order in dt,the surface force on a film's end*,transient conduction in a slab follows the erf solution,energy is conserved to round-off*,a freezing particle stays in the mushy range*")
  set_tests_properties(verification_under_sanitizers PROPERTIES LABELS "sanitize" TIMEOUT 600
    ENVIRONMENT "RIME_DATA_DIR=${PROJECT_SOURCE_DIR}/data" WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endif()

# libFuzzer on the case-file parser (its sources carry -fsanitize=fuzzer-no-link: modules/CMakeLists.txt),
# seeded from the shipped cases, for a bounded time.
if(RIME_BUILD_FUZZ AND RIME_BUILD_APPS)
  add_executable(rime_fuzz_case_file fuzz/fuzz_case_file.cpp)
  target_link_libraries(rime_fuzz_case_file PRIVATE rime)
  target_compile_options(rime_fuzz_case_file PRIVATE -fsanitize=fuzzer-no-link)
  target_link_options(rime_fuzz_case_file PRIVATE -fsanitize=fuzzer)
  set(RIME_FUZZ_SECONDS 30 CACHE STRING "how long CI fuzzes the case-file parser, s")
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus)
  add_test(NAME fuzz_case_file
    COMMAND rime_fuzz_case_file -max_total_time=${RIME_FUZZ_SECONDS} -timeout=10 -print_final_stats=1
            ${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus)
  set_tests_properties(fuzz_case_file PROPERTIES LABELS "fuzz" TIMEOUT 600)
endif()
