# Hard cases (CTest label "hard", names "hard.*"): stiff material, a 10 m/s impact, radius
# ratio 10, the paper's bar flush with the wall, a 20k-particle column, dt beyond the
# stability limit. Each runs the granmix binary as a child process (the app tests' helpers);
# the whole suite takes a few minutes on 2 cores (measured time in .ci/run's comment).
# GRANMIX_HARD_REDUCED=1 shrinks the two largest cases (for the sanitizer build).
add_executable(granmix_hard_tests
  ${PROJECT_SOURCE_DIR}/tests/app/main.cpp
  ${PROJECT_SOURCE_DIR}/tests/app/app_test_support.cpp
  test_hard.cpp
)
target_include_directories(granmix_hard_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/app)
target_link_libraries(granmix_hard_tests PRIVATE granmix_driver granmix_analysis GTest::gtest granmix_warnings)
add_dependencies(granmix_hard_tests granmix)
target_compile_definitions(granmix_hard_tests PRIVATE
  GRANMIX_EXE="$<TARGET_FILE:granmix>"
  GRANMIX_SCENES_DIR="${PROJECT_SOURCE_DIR}/apps/scenes"
  GRANMIX_APP_SCRATCH="${CMAKE_CURRENT_BINARY_DIR}/scratch")
gtest_discover_tests(granmix_hard_tests TEST_PREFIX "hard." DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS hard ENVIRONMENT "OMP_PROC_BIND=false" TIMEOUT 600)
