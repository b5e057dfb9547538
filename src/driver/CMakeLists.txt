# granmix_driver: what `granmix run` and `granmix info` do (backend and Kokkos session, the
# run sequence settle -> main loop -> output, progress), kept out of apps/granmix.cpp so that
# tests can drive a run step by step. Headers are included as "driver/...".
add_library(granmix_driver STATIC
  backend.cpp
  observables.cpp
  progress.cpp
  run_job.cpp
)
target_include_directories(granmix_driver PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(granmix_driver PUBLIC granmix_scene granmix_io PRIVATE granmix_warnings)
# The version `granmix info` prints and every output file records (granmix_version).
target_compile_definitions(granmix_driver PRIVATE GRANMIX_VERSION="${PROJECT_VERSION}")
