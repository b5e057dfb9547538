# granmix_scene: the scene file (TOML) layer and bed preparation.

# Embed apps/scenes/paper.toml as bytes; editing the file re-runs CMake (CONFIGURE_DEPENDS),
# so the built-in scene is always identical to it.
set(GRANMIX_PAPER_TOML ${PROJECT_SOURCE_DIR}/apps/scenes/paper.toml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${GRANMIX_PAPER_TOML})
file(READ ${GRANMIX_PAPER_TOML} GRANMIX_PAPER_TOML_HEX HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "'\\\\x\\1'," GRANMIX_PAPER_TOML_BYTES "${GRANMIX_PAPER_TOML_HEX}")
configure_file(paper_scene_text.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/paper_scene_text.hpp @ONLY)

add_library(granmix_scene STATIC
  scene_parse.cpp
  scene_write.cpp
  scene_keys.cpp
  scene_reader.cpp
  bed.cpp
  bed_csv.cpp
  engine_config.cpp
  bed_check.cpp
  initial_state.cpp
  ensemble_perturbation.cpp
)
granmix_sanitized_at_O0(scene_parse.cpp scene_keys.cpp scene_reader.cpp scene_write.cpp engine_config.cpp initial_state.cpp bed_csv.cpp)
granmix_host_only(scene_parse.cpp scene_write.cpp scene_keys.cpp scene_reader.cpp)
# Users include "scene/scene.hpp", "scene/bed.hpp", "scene/engine_config.hpp", "scene/input_error.hpp",
# "scene/initial_state.hpp".
target_include_directories(granmix_scene PUBLIC ${PROJECT_SOURCE_DIR}/src
                                         PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
# granmix_io: the beds read from an output file or a checkpoint (initial_state.hpp).
target_link_libraries(granmix_scene PUBLIC granmix_core granmix_io PkgConfig::TOMLPP PRIVATE granmix_warnings)
