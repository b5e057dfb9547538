# Host-only tests of the scene layer (parsing, validation, writer, bed preparation, engine config).
# All names start with "scene.".
add_executable(granmix_scene_tests
  test_parse.cpp
  test_validation.cpp
  test_bed.cpp
  test_engine_config.cpp
  test_ensemble.cpp
)
target_link_libraries(granmix_scene_tests PRIVATE granmix_test_main granmix_scene GTest::gtest granmix_warnings)
# The tests read the shipped scenes and write scratch files in the build folder.
target_compile_definitions(granmix_scene_tests PRIVATE
  GRANMIX_SCENES_DIR="${PROJECT_SOURCE_DIR}/apps/scenes"
  GRANMIX_SCENE_SCRATCH="${CMAKE_CURRENT_BINARY_DIR}")
gtest_discover_tests(granmix_scene_tests TEST_PREFIX "scene." DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT "OMP_PROC_BIND=false")
granmix_host_test_options(granmix_scene_tests)
