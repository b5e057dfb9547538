# granmix_driver: what `granmix run`, `granmix analyze` and `granmix info` do (backend and Kokkos
# session, the run sequence settle -> main loop -> output, progress, restart,
# SIGINT/SIGTERM, the run's analysis columns and /summary), kept out of apps/granmix.cpp so that
# tests can drive a run step by step. Headers are included as "driver/...".
add_library(granmix_driver STATIC
  backend.cpp
  energy_jump.cpp
  observables.cpp
  position_reference.cpp
  progress.cpp
  restart.cpp
  run_analysis.cpp
  run_job.cpp
  run_options.cpp
  run_results.cpp
  run_summary.cpp
  schedule.cpp
  stop_signal.cpp
  timeseries_row.cpp
)
granmix_sanitized_at_O0(backend.cpp progress.cpp restart.cpp run_analysis.cpp run_job.cpp run_options.cpp schedule.cpp)
target_include_directories(granmix_driver PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(granmix_driver PUBLIC granmix_scene granmix_io granmix_analysis PRIVATE granmix_warnings)
# The version `granmix info` prints and every output file records (granmix_version).
target_compile_definitions(granmix_driver PRIVATE GRANMIX_VERSION="${PROJECT_VERSION}")
