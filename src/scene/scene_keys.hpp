#pragma once
//! The scene format's keys, one entry each in the format's order: the list from which the
//! parser's schema (which tables and keys a file may have), the writer (to_toml) and Scene's
//! equality are derived (internal to granmix_scene). What a key's value may be, and how it
//! combines with the others, is the parser's (scene_parse.cpp); its documentation is
//! apps/scenes/README.md, whose key tables a test compares with this list.
//! Adding a key: its member in scene.hpp, its entry here, its reading in scene_parse.cpp and
//! its row in the README.
#include "scene.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace granmix::scene_detail {

struct SceneKey {
  const char* table;
  const char* key;
  //! The key's value as to_toml writes it (the text after "key = "), or nullopt where the scene
  //! has no such key: every [stirrer] key of a scene without a bar, the generator's keys of a
  //! bed read from a file, particles.file of a generated bed.
  std::function<std::optional<std::string>(const Scene&)> write;
  //! Whether two scenes agree on the members behind the key (written or not).
  std::function<bool(const Scene&, const Scene&)> same;
};

const std::vector<SceneKey>& scene_key_table();

}  // namespace granmix::scene_detail
