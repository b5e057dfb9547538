# granmix_study: `granmix study` (a study file -> one settled bed -> every run as a child
# process of the granmix binary -> summary.csv -> figures) and `granmix plot` (runs the plot
# script). Host code only. Headers are included as "study/...".
set(granmix_study_sources
  ensemble_statistics.cpp
  figure_manifest.cpp
  fingerprint.cpp
  marker.cpp
  plot_script.cpp
  process_pool.cpp
  run_attempt.cpp
  run_claim.cpp
  slurm_script.cpp
  slurm_settings.cpp
  study_file.cpp
  study_folder.cpp
  study_job.cpp
  study_plan.cpp
  summary_table.cpp
  unfinished_report.cpp
)
add_library(granmix_study STATIC ${granmix_study_sources})
granmix_sanitized_at_O0(${granmix_study_sources})
granmix_host_only(figure_manifest.cpp study_file.cpp summary_table.cpp)
target_include_directories(granmix_study PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(granmix_study PUBLIC granmix_driver PRIVATE granmix_warnings)
# Where the plot script is: the source tree (a build used in place) and the install prefix.
include(GNUInstallDirs)
target_compile_definitions(granmix_study PRIVATE
  GRANMIX_SOURCE_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/apps/scripts"
  GRANMIX_INSTALL_SCRIPTS_DIR="${CMAKE_INSTALL_FULL_DATADIR}/granmix")
