# granmix_analysis: the paper's mixing and segregation measures (Pi, P_B, <Y>, H_PB) and the
# field's mixing indices (Lacey, nearest-neighbour, Doucet) as host functions over particle
# states, and the offline analysis of an output file. Headers are included as "analysis/...".
# granmix_scene supplies the stored scene's defaults.
add_library(granmix_analysis STATIC
  doucet.cpp
  lacey.cpp
  mixing.cpp
  nearest_neighbour.cpp
  particle_order.cpp
  radius_search_grid.cpp
  segregation.cpp
  size_classes.cpp
  state.cpp
  stroke_ends.cpp
  strokes.cpp
  analyze_file.cpp
)
target_include_directories(granmix_analysis PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(granmix_analysis PUBLIC granmix_io granmix_scene Eigen3::Eigen PRIVATE granmix_warnings)
