# Hard cases (CTest label "hard", names "hard.*"): stiff material, a 10 m/s impact, radius
# ratio 10, the paper's bar flush with the wall, a 20k-particle column, dt beyond the
# stability limit. Each runs the granmix binary as a child process (the app tests' helpers);
# the whole suite takes a few minutes on 2 cores (measured time in .ci/run's comment).
# GRANMIX_HARD_REDUCED=1 shrinks the two largest cases (for the sanitizer build).
# The shared GoogleTest main (tests/test_main.cpp); the app tests' helpers are compiled here,
# with this folder's scratch path.
add_executable(granmix_hard_tests
  ${PROJECT_SOURCE_DIR}/tests/app/app_test_support.cpp
  test_hard.cpp
)
target_include_directories(granmix_hard_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/app)
target_link_libraries(granmix_hard_tests PRIVATE granmix_test_main granmix_driver granmix_analysis GTest::gtest granmix_warnings)
add_dependencies(granmix_hard_tests granmix)
target_compile_definitions(granmix_hard_tests PRIVATE
  GRANMIX_EXE="$<TARGET_FILE:granmix>"
  GRANMIX_SCENES_DIR="${PROJECT_SOURCE_DIR}/apps/scenes"
  GRANMIX_APP_SCRATCH="${CMAKE_CURRENT_BINARY_DIR}/scratch")
# The 20k column runs the binary on 2 threads where Kokkos has OpenMP: it is its own CTest test
# that asks for 2 processors, so that under ctest -j 2 it runs alone (the discovered tests all
# get the same properties, so it is left out of the discovery). Beside another test its
# threads' barriers wait on a descheduled thread: it
# took 58 s in the last CI run of build/ (CTestCostData average 16.8 s).
set(granmix_hard_column Hard.TwentyThousandColumnSettling)
if(GRANMIX_HAVE_OPENMP AND NOT CMAKE_VERSION VERSION_LESS 3.22)
  gtest_discover_tests(granmix_hard_tests TEST_PREFIX "hard." DISCOVERY_TIMEOUT 60 TEST_FILTER "-${granmix_hard_column}"
                       PROPERTIES LABELS hard ENVIRONMENT "OMP_PROC_BIND=false" TIMEOUT 600)
  add_test(NAME hard.${granmix_hard_column} COMMAND granmix_hard_tests --gtest_filter=${granmix_hard_column})
  set_tests_properties(hard.${granmix_hard_column} PROPERTIES LABELS hard ENVIRONMENT "OMP_PROC_BIND=false" TIMEOUT 600
                       PROCESSORS 2)
else()
  # Serial-only Kokkos: the column runs on 1 thread (or CMake < 3.22 has no TEST_FILTER).
  gtest_discover_tests(granmix_hard_tests TEST_PREFIX "hard." DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS hard ENVIRONMENT "OMP_PROC_BIND=false" TIMEOUT 600)
endif()
