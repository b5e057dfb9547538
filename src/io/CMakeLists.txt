# granmix_io: every file format granmix writes and reads: the output (timeseries, particle
# snapshots, XDMF sidecar, /summary, /analysis), its truncation for a restart, and checkpoints.
add_library(granmix_io STATIC
  analysis_series.cpp
  checkpoint.cpp
  h5_util.cpp
  output_file.cpp
  output_truncation.cpp
  reader.cpp
  results_copy.cpp
  snapshot.cpp
  snapshot_h5.cpp
  summary.cpp
  xdmf.cpp
)
granmix_sanitized_at_O0(h5_util.cpp output_file.cpp output_truncation.cpp reader.cpp snapshot_h5.cpp xdmf.cpp)
# Headers are included as <io/...>.
target_include_directories(granmix_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
# A checkpoint records the bed extent (scene/bed_extent.hpp, a plain struct: no link to granmix_scene).
target_link_libraries(granmix_io PUBLIC granmix_core PRIVATE granmix_warnings)
if(TARGET HDF5::HDF5)
  target_link_libraries(granmix_io PUBLIC HDF5::HDF5)
else()
  target_include_directories(granmix_io SYSTEM PUBLIC ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
  target_compile_definitions(granmix_io PUBLIC ${HDF5_C_DEFINITIONS} ${HDF5_DEFINITIONS})
  target_link_libraries(granmix_io PUBLIC ${HDF5_C_LIBRARIES})
endif()
