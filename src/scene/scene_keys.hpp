#pragma once
//! The scene format's keys, one entry each in the format's order (internal to granmix_scene).
//! An entry says everything about its key: its table and name, the member of Scene it sets,
//! the type of its value, what its absence means (required, or a default), its rules, and
//! which scenes have it. The parser (which tables and keys a file may have, how each is read
//! and checked: scene_parse.cpp), the writer (to_toml) and Scene's equality are derived from
//! this list; apps/scenes/README.md documents it, and a test compares its key tables with it.
//! Adding a key: its member in scene.hpp, its entry in scene_keys.cpp, its row in the README,
//! and a valid change of it in the test SceneRoundTrip.EqualityAndTheWriterNoticeEveryKey
//! (tests/scene/test_parse.cpp), which names the key until it has one.
#include "scene.hpp"
#include "scene_reader.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace granmix::scene_detail {

//! Which scenes have a key.
enum class KeyScope {
  every_scene,
  bar,            //!< a [stirrer] key: the scene has it where the document has that table
  generated_bed,  //!< a key of the bed generator: the scene has it where there is no particles.file
  bed_file,       //!< particles.file: the scene has it where the document gives it
};

struct SceneKey {
  const char* table;
  const char* key;
  KeyScope scope;
  //! Reads the key into the scene: its value of the right type, or where the document has none
  //! its default (or "missing (required)"); fails with the key's message. A key the scene cannot
  //! have is left alone: the [stirrer] keys of a document without that table, the generator's
  //! keys beside particles.file (where the document gives one of them, that is the error).
  std::function<void(const SceneReader&, Scene&)> read;
  //! Fails where the key's value (given or its default) breaks one of its rules. Run once every
  //! key of its table is read: a rule may use the keys of its own table and of those before it.
  std::function<void(const SceneReader&, const Scene&)> check;
  //! The key's value as to_toml writes it (the text after "key = "), or nullopt where the scene
  //! has no such key: every [stirrer] key of a scene without a bar, the generator's keys of a
  //! bed read from a file, particles.file of a generated bed.
  std::function<std::optional<std::string>(const Scene&)> write;
  //! Whether two scenes agree on the members behind the key (written or not).
  std::function<bool(const Scene&, const Scene&)> same;
};

const std::vector<SceneKey>& scene_key_table();

}  // namespace granmix::scene_detail
