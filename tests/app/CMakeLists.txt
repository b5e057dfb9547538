# Tests of the granmix program and its driver: exit codes and messages of the CLI (the built
# binary, run as a child process), the output file of a short run, --initial, settling, the
# snapshot-equals-memory check (in-process, through RunJob), the analysis columns and
# `granmix analyze`, checkpoint/restart (bitwise continuation, SIGINT/SIGTERM, kill -9), the
# binary's whole output files across threads, backends and rebuild schedules (same_file.py).
# All names start with "app.".
# The helpers are compiled once for the three app executables instead of once per executable
# (measured: app_test_support.cpp 2.0-2.2 s of CPU in Release, 3.5-4.3 s with ASan+UBSan); the
# GoogleTest main is the shared one (tests/test_main.cpp), compiled once for every suite.
add_library(granmix_app_test_support OBJECT app_test_support.cpp)
add_executable(granmix_app_tests
  test_cli.cpp
  test_run_output.cpp
  test_snapshot_state.cpp
  test_analysis_run.cpp
  test_restart_run.cpp
  test_observables.cpp
)
# Settling the 400-particle paper box takes ~10 s; its checks share one settled bed, so they
# run in one process (one CTest test, app.settle) instead of one process per check.
add_executable(granmix_app_settle_tests test_settle.cpp)
# The whole-file determinism checks run the binary on 2 threads: one CTest test
# (app.cli_determinism) that asks for 2 processors, so that under ctest -j 2 it runs alone
# (beside another test, its 2-thread runs wait at every barrier on a descheduled thread).
add_executable(granmix_app_determinism_tests test_cli_determinism.cpp)
foreach(exe granmix_app_tests granmix_app_settle_tests granmix_app_determinism_tests)
  target_link_libraries(${exe} PRIVATE granmix_test_main granmix_app_test_support)
endforeach()
# (The helpers' object library gets the same macros as the executables.)
foreach(exe granmix_app_test_support granmix_app_tests granmix_app_settle_tests granmix_app_determinism_tests)
  target_link_libraries(${exe} PRIVATE granmix_driver granmix_analysis GTest::gtest granmix_warnings)
  add_dependencies(${exe} granmix)
  target_compile_definitions(${exe} PRIVATE
    GRANMIX_EXE="$<TARGET_FILE:granmix>"
    GRANMIX_SCENES_DIR="${PROJECT_SOURCE_DIR}/apps/scenes"
    GRANMIX_APP_SCRATCH="${CMAKE_CURRENT_BINARY_DIR}/scratch"
    GRANMIX_SAME_FILE_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/same_file.py")
endforeach()
# One thread: the in-process runs use Serial and the children are asked for --threads 1 or
# the serial backend, so the tests behave the same on a busy machine.
gtest_discover_tests(granmix_app_tests TEST_PREFIX "app." DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT "OMP_PROC_BIND=false;OMP_NUM_THREADS=1" TIMEOUT 300)
add_test(NAME app.settle COMMAND granmix_app_settle_tests)
set_tests_properties(app.settle PROPERTIES ENVIRONMENT "OMP_PROC_BIND=false;OMP_NUM_THREADS=1" TIMEOUT 300)
add_test(NAME app.cli_determinism COMMAND granmix_app_determinism_tests)
set_tests_properties(app.cli_determinism PROPERTIES ENVIRONMENT "OMP_PROC_BIND=false;OMP_NUM_THREADS=1" TIMEOUT 600
                     PROCESSORS 2)
foreach(target granmix_app_test_support granmix_app_tests granmix_app_settle_tests granmix_app_determinism_tests)
  granmix_host_test_options(${target})
endforeach()
