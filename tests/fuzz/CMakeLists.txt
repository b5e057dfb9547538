# Bad-input fuzz test of the granmix program: several hundred malformed scene files, --set
# overrides, command lines and input files (--initial, --restart, analyze), each run through
# the real binary with a timeout. Every one must end with exit code 2 and a message on stderr:
# no crash (signal), no hang (timeout), no 0 or 1. A second, smaller set of absurd values that
# the scene's documented ranges allow (1e308, 1e-308, ...) must end with 0, 2 or 3: no crash,
# no hang, no internal failure or sanitizer report (exit 1).
add_executable(granmix_fuzz_tests fuzz_cli.cpp)
target_link_libraries(granmix_fuzz_tests PRIVATE granmix_test_main GTest::gtest granmix_warnings)
add_dependencies(granmix_fuzz_tests granmix)
target_compile_definitions(granmix_fuzz_tests PRIVATE
  GRANMIX_EXE="$<TARGET_FILE:granmix>"
  GRANMIX_FUZZ_SCRATCH="${CMAKE_CURRENT_BINARY_DIR}/scratch")
add_test(NAME fuzz.bad_input COMMAND granmix_fuzz_tests)
# The timeout only catches a hung test: the sanitized build takes 130-240 s on a 2-core machine.
set_tests_properties(fuzz.bad_input PROPERTIES ENVIRONMENT "OMP_PROC_BIND=false;OMP_NUM_THREADS=1" TIMEOUT 900)
granmix_host_test_options(granmix_fuzz_tests)
