# Tests of `granmix study` and `granmix plot`: the study file (sweep expansion, duplicate
# removal, bad files exit 2 naming the key, in-process and through the binary), a tiny study end
# to end (2 jobs, CSV and figures), resuming (finished runs skipped, truncated or unmarked ones
# redone), claims (a run another process works on is left alone), each run's resolved scene
# against its summary.csv row, and the Slurm script (its
# header and site settings; run under a stand-in sbatch, slurm_stub/sbatch, and by hand).
# The children are real granmix runs of a few dozen particles on one thread. Names start with "study.".
add_executable(granmix_study_tests
  test_study_file.cpp
  test_study_run.cpp
  test_slurm.cpp
  test_run_claim.cpp
  test_initial_checkpoint.cpp
  test_study_scenes.cpp
  test_study_ensembles.cpp
  ${PROJECT_SOURCE_DIR}/tests/app/app_test_support.cpp
)
target_include_directories(granmix_study_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/app)
target_link_libraries(granmix_study_tests PRIVATE granmix_test_main granmix_study GTest::gtest granmix_warnings)
add_dependencies(granmix_study_tests granmix)
target_compile_definitions(granmix_study_tests PRIVATE
  GRANMIX_EXE="$<TARGET_FILE:granmix>"
  GRANMIX_STUDY_DIR="${PROJECT_SOURCE_DIR}/apps/studies"
  GRANMIX_APP_SCRATCH="${CMAKE_CURRENT_BINARY_DIR}/scratch"
  GRANMIX_SLURM_STUB_DIR="${CMAKE_CURRENT_SOURCE_DIR}/slurm_stub")
gtest_discover_tests(granmix_study_tests TEST_PREFIX "study." DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT "OMP_PROC_BIND=false;OMP_NUM_THREADS=1" TIMEOUT 120)
granmix_host_test_options(granmix_study_tests)
