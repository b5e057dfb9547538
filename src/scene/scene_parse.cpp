// The scene parser: TOML text + overrides -> validated, fully resolved Scene.
// Order of work: syntax, overrides, then every table and key against the schema (so a typo
// is reported as a typo, not as a missing key), then the tables in the format's order: each
// table's keys read (types and forms, defaults, required keys), then their rules (ranges,
// combinations).
#include "input_error.hpp"
#include "scene.hpp"
#include "scene_keys.hpp"
#include "scene_reader.hpp"
#include "toml_text.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace granmix {

namespace {

using scene_detail::allowed_list;
using scene_detail::scene_key_table;
using scene_detail::SceneKey;
using scene_detail::SceneReader;

struct TableSchema {
  const char* name;
  std::vector<const char*> keys;
};

//! The tables and their keys, in the format's order (from the key table, scene_keys.hpp).
const std::vector<TableSchema>& schema() {
  static const std::vector<TableSchema> s = [] {
    std::vector<TableSchema> tables;
    for (const SceneKey& k : scene_key_table()) {
      if (tables.empty() || std::string_view(tables.back().name) != k.table) tables.push_back({k.table, {}});
      tables.back().keys.push_back(k.key);
    }
    return tables;
  }();
  return s;
}

// The particle generator's keys: overriding particles.file drops them from the base scene,
// overriding one of them drops the base's particles.file (the two sources exclude each other).
std::vector<std::string> generator_keys() {
  std::vector<std::string> keys;
  for (const SceneKey& k : scene_key_table())
    if (k.scope == scene_detail::KeyScope::generated_bed) keys.emplace_back(k.key);
  return keys;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

//! Rejects unknown tables and keys before anything is read.
void check_schema(const toml::table& root, const SceneReader& r) {
  std::vector<const char*> tables;
  for (const auto& t : schema()) tables.push_back(t.name);
  for (const auto& [name, node] : root) {
    const std::string tname(name.str());
    const auto it =
        std::find_if(schema().begin(), schema().end(), [&](const TableSchema& s) { return tname == s.name; });
    if (it == schema().end()) {
      if (node.is_table()) r.fail(tname, nullptr, "unknown table [" + tname + "]; " + allowed_list(tables, tname));
      r.fail(tname, &node,
             "unknown top-level key (every key belongs to a table; tables " + allowed_list(tables, tname) + ")");
    }
    if (!node.is_table()) r.fail(tname, &node, "must be a table [" + tname + "]");
    for (const auto& [key, value] : *node.as_table()) {
      const std::string k(key.str());
      if (std::find_if(it->keys.begin(), it->keys.end(), [&](const char* s) { return k == s; }) == it->keys.end())
        r.fail(tname + "." + k, &value, "unknown key in [" + tname + "]; " + allowed_list(it->keys, k));
    }
  }
  for (const char* required : {"domain", "particles", "material"})
    if (!root.contains(required)) r.fail(required, nullptr, std::string("missing table [") + required + "] (required)");
}

//! An override's text for a message, quoted, its control characters but tab escaped (\n, \r,
//! \xNN), so that the message stays one line.
std::string override_text(const std::string& text) {
  std::string q = "'";
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n')
      q += "\\n";
    else if (c == '\r')
      q += "\\r";
    else if ((u < 0x20 && c != '\t') || u == 0x7f) {
      static const char* const hex = "0123456789abcdef";
      q += "\\x";
      q += hex[u >> 4];
      q += hex[u & 15];
    } else
      q += c;
  }
  return q + "'";
}

//! Applies "table.key=value" overrides to the document; records which keys they set.
std::map<std::string, std::string> apply_overrides(toml::table& root, const std::vector<std::string>& overrides) {
  std::map<std::string, std::string> set;  // key -> override text
  std::vector<std::pair<std::string, std::string>> parsed;
  for (const std::string& o : overrides) {
    const auto eq = o.find('=');
    const std::string key = trim(o.substr(0, eq));
    const auto dot = key.find('.');
    if (eq == std::string::npos || dot == std::string::npos || dot == 0 || dot + 1 == key.size() ||
        key.find('.', dot + 1) != std::string::npos)
      throw InputError(
          key, "scene error: override " + override_text(o) + ": expected table.key=value (e.g. time.duration=5)");
    parsed.emplace_back(key, trim(o.substr(eq + 1)));
    set[key] = o;
  }

  // The two bed sources exclude each other: switching source by override drops the other one.
  const std::vector<std::string> generators = generator_keys();
  bool file_set = set.count("particles.file") != 0, generator_set = false;
  for (const auto& g : generators) generator_set = generator_set || set.count("particles." + g) != 0;
  if (auto* p = root["particles"].as_table()) {
    if (file_set && !generator_set)
      for (const auto& g : generators) p->erase(g);
    if (generator_set && !file_set) p->erase("file");
  }

  for (const auto& [key, value] : parsed) {
    const std::string t = key.substr(0, key.find('.')), k = key.substr(key.find('.') + 1);
    toml::table holder;
    try {
      holder = toml::parse("v = " + value + "\n", std::string_view("<override>"));
    } catch (const toml::parse_error&) {
      holder = toml::table{};  // not TOML: a bare word, taken as a string
      holder.insert("v", value);
    }
    if (holder.size() != 1 || !holder.contains("v"))
      throw InputError(key,
                       "scene error: override " + override_text(set[key]) + ": the value must be a single TOML value");
    toml::node* target = root.get(t);
    if (!target) target = &root.insert(t, toml::table{}).first->second;
    auto* tab = target->as_table();
    if (!tab)
      throw InputError(
          t, "scene error: override " + override_text(set[key]) + ": '" + t + "' is not a table in the scene");
    holder.get("v")->visit([&](auto&& v) { tab->insert_or_assign(k, v); });
  }
  return set;
}

//! Every key of the table, a table at a time: its keys read, then their rules checked (so that
//! a rule may use every key of its table and of the tables before it).
Scene read_scene(const SceneReader& r) {
  Scene s;
  const auto& keys = scene_key_table();
  for (auto first = keys.begin(); first != keys.end();) {
    const auto last =
        std::find_if(first, keys.end(), [&](const SceneKey& k) { return std::string_view(k.table) != first->table; });
    for (auto k = first; k != last; ++k) k->read(r, s);
    for (auto k = first; k != last; ++k) k->check(r, s);
    first = last;
  }
  return s;
}

Scene parse_scene_in(const std::string& toml_text, const std::vector<std::string>& overrides, const std::string& origin,
                     const std::filesystem::path& base_dir) {
  toml::table root;
  try {
    root = toml::parse(toml_text, std::string_view(origin));
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw InputError("", "scene error: " + origin + ":" + std::to_string(b.line) + ":" + std::to_string(b.column) +
                             ": invalid TOML: " + std::string(e.description()));
  }
  const auto overridden = apply_overrides(root, overrides);
  const SceneReader reader(root, origin, overridden);
  check_schema(root, reader);
  Scene s = read_scene(reader);
  // A bed file named in the scene file is relative to that file, one named on the command line is not.
  if (!s.particles.file.empty() && !reader.overridden("particles.file") && !base_dir.empty()) {
    const std::filesystem::path f(s.particles.file);
    if (f.is_relative()) s.particles.file = (base_dir / f).lexically_normal().string();
  }
  return s;
}

}  // namespace

std::vector<std::pair<std::string, std::vector<std::string>>> scene_keys() {
  std::vector<std::pair<std::string, std::vector<std::string>>> keys;
  for (const TableSchema& t : schema())
    keys.emplace_back(t.name, std::vector<std::string>(t.keys.begin(), t.keys.end()));
  return keys;
}

Scene parse_scene(const std::string& toml_text, const std::vector<std::string>& overrides, const std::string& origin) {
  return parse_scene_in(toml_text, overrides, origin, {});
}

Scene load_scene_file(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("", "scene error: cannot read scene file '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError("", "scene error: cannot read scene file '" + path + "'");
  return parse_scene_in(text.str(), overrides, path, std::filesystem::path(path).parent_path());
}

}  // namespace granmix
