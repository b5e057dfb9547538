# Host-only tests of granmix_analysis: cell list against brute force, analytic velocity
# fields, the P_B window integral, bed heights, the mixing indices (Lacey, nearest-neighbour,
# Doucet) on hand-built beds and against references written from their definitions, and the
# file layer on synthetic files.
add_executable(granmix_analysis_tests
  test_mixing.cpp
  test_time_average.cpp
  test_segregation.cpp
  test_bed_height_median.cpp
  test_analyze_file.cpp
  test_stroke_ends.cpp
  test_lacey.cpp
  test_nearest_neighbour.cpp
  test_doucet.cpp
  test_state_indices.cpp
  test_analyze_job.cpp
)
# granmix_driver: `granmix analyze` (run_analysis.hpp) on synthetic files.
target_link_libraries(granmix_analysis_tests PRIVATE granmix_test_main granmix_analysis granmix_driver GTest::gtest granmix_warnings)
# Scratch files go to the build folder.
target_compile_definitions(granmix_analysis_tests PRIVATE GRANMIX_ANALYSIS_SCRATCH="${CMAKE_CURRENT_BINARY_DIR}")
gtest_discover_tests(granmix_analysis_tests TEST_PREFIX "analysis." DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT "OMP_PROC_BIND=false")
granmix_host_test_options(granmix_analysis_tests)
