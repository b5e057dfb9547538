// The study file parser (see study_file.hpp and apps/studies/README.md).
#include "study/study_file.hpp"

#include <driver/restart_keys.hpp>
#include <driver/timeseries_columns.hpp>
#include <scene/input_error.hpp>
#include <scene/scene.hpp>
#include <scene/toml_text.hpp>

#include <scene/toml.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace granmix::study {

namespace {

using scene_detail::show;

//! Reads one table of the study file; every error names the key path ("sweep[1].vary") and the file.
class TableReader {
 public:
  TableReader(const toml::table& table, std::string path, std::string origin)
      : table_(table), path_(std::move(path)), origin_(std::move(origin)) {}

  //! Unknown keys are errors: a typo must not silently drop a run or a figure.
  void allow_only(std::initializer_list<const char*> keys) const {
    for (const auto& [k, _] : table_) {
      bool known = false;
      std::string list;
      for (const char* a : keys) {
        known = known || k.str() == a;
        list += std::string(list.empty() ? "" : ", ") + a;
      }
      if (!known) fail(key(std::string(k.str())), "unknown key (allowed here: " + list + ")");
    }
  }

  std::string key(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }

  [[noreturn]] void fail(const std::string& full_key, const std::string& why) const {
    throw InputError(full_key, "study error: " + full_key + ": " + why + " (in " + origin_ + ")");
  }

  const toml::node* get(const char* k) const { return table_.get(k); }

  std::string string(const char* k, const std::string& fallback, bool required = false) const {
    const toml::node* n = get(k);
    if (!n) {
      if (required) fail(key(k), "required key missing");
      return fallback;
    }
    const auto* s = n->as_string();
    if (!s) fail(key(k), "= " + show(*n) + ": must be a string");
    if (s->get().empty()) fail(key(k), "must not be empty");
    return s->get();
  }

  //! A whole number >= 1 (members), or fallback when absent.
  int count(const char* k, int fallback) const {
    const toml::node* n = get(k);
    if (!n) return fallback;
    const auto* i = n->as_integer();
    if (!i || i->get() < 1 || i->get() > 1000) fail(key(k), "= " + show(*n) + ": must be a whole number in [1, 1000]");
    return static_cast<int>(i->get());
  }

  std::vector<std::string> strings(const char* k) const {
    std::vector<std::string> out;
    const toml::node* n = get(k);
    if (!n) return out;
    const auto* a = n->as_array();
    if (!a) fail(key(k), "= " + show(*n) + ": must be a list of strings");
    for (const auto& e : *a) {
      if (!e.is_string()) fail(key(k), "= " + show(*n) + ": must be a list of strings");
      out.push_back(e.as_string()->get());
    }
    return out;
  }

  std::vector<double> numbers(const char* k) const {
    std::vector<double> out;
    const toml::node* n = get(k);
    if (!n) return out;
    const auto* a = n->as_array();
    if (!a) fail(key(k), "= " + show(*n) + ": must be a list of numbers");
    for (const auto& e : *a) {
      if (const auto* i = e.as_integer())
        out.push_back(static_cast<double>(i->get()));
      else if (const auto* f = e.as_floating_point())
        out.push_back(f->get());
      else
        fail(key(k), "= " + show(*n) + ": must be a list of numbers");
    }
    return out;
  }

  const toml::table* table(const char* k) const {
    const toml::node* n = get(k);
    if (!n) return nullptr;
    if (!n->is_table())
      fail(key(k), "= " + show(*n) + ": must be a table of scene keys, e.g. { \"material.friction\" = 0.5 }");
    return n->as_table();
  }

  const std::string& origin() const { return origin_; }

 private:
  const toml::table& table_;
  std::string path_, origin_;
};

//! Scene keys of a `set` or `vary` table, flattened: { material = { friction = 0.5 } } and
//! { "material.friction" = 0.5 } both give material.friction. Values are kept as nodes.
void flatten(const toml::table& t, const std::string& prefix,
             std::vector<std::pair<std::string, const toml::node*>>& out) {
  for (const auto& [k, v] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const auto* sub = v.as_table())
      flatten(*sub, key, out);
    else
      out.emplace_back(key, &v);
  }
}

//! A scene key must name table.key: a bare "friction" would only fail later, inside a child run.
void check_scene_key(const TableReader& r, const std::string& where, const std::string& key) {
  if (key.find('.') == std::string::npos || key.front() == '.' || key.back() == '.')
    r.fail(where, "'" + key + "' is not a scene key; write table.key, e.g. material.friction");
}

std::vector<Override> overrides_of(const TableReader& r, const char* k) {
  std::vector<Override> out;
  const toml::table* t = r.table(k);
  if (!t) return out;
  std::vector<std::pair<std::string, const toml::node*>> flat;
  flatten(*t, "", flat);
  for (const auto& [key, node] : flat) {
    check_scene_key(r, r.key(k) + "." + key, key);
    out.push_back({key, show(*node)});
  }
  return out;
}

bool valid_name(const std::string& name) {
  if (name.empty() || name.front() == '.') return false;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
  return true;
}

//! [[sweep]]: fixed `set` plus `vary` lists; several lists give every combination, in the
//! order written (the first key varies slowest).
void expand_sweep(const TableReader& r, std::vector<RunSpec>& runs) {
  r.allow_only({"name", "set", "vary", "members"});
  const std::string name = r.string("name", "", true);
  const int members = r.count("members", 0);
  if (!valid_name(name)) r.fail(r.key("name"), "'" + name + "': use letters, digits, '_', '-', '.' (it names files)");
  const std::vector<Override> fixed = overrides_of(r, "set");
  const toml::table* vary = r.table("vary");
  if (!vary || vary->empty()) r.fail(r.key("vary"), "required: the scene keys to sweep, each with a list of values");
  std::vector<std::pair<std::string, const toml::node*>> flat;
  flatten(*vary, "", flat);
  std::vector<std::pair<std::string, std::vector<std::string>>> axes;
  for (const auto& [key, node] : flat) {
    const std::string where = r.key("vary") + "." + key;
    check_scene_key(r, where, key);
    const auto* list = node->as_array();
    if (!list || list->empty()) r.fail(where, "= " + show(*node) + ": must be a non-empty list of values");
    std::vector<std::string> values;
    for (const auto& v : *list) {
      if (v.is_table() || v.is_array())
        r.fail(where, "= " + show(*node) + ": each value must be a number, string or boolean");
      values.push_back(show(v));
    }
    axes.emplace_back(key, values);
  }
  std::vector<std::size_t> index(axes.size(), 0);
  while (true) {
    RunSpec run;
    run.overrides = fixed;
    run.members = members;
    std::vector<std::string> texts;
    for (std::size_t a = 0; a < axes.size(); ++a) {
      run.overrides.push_back({axes[a].first, axes[a].second[index[a]]});
      texts.push_back(axes[a].second[index[a]]);
    }
    run.name = sweep_run_name(name, texts);
    runs.push_back(std::move(run));
    std::size_t a = axes.size();  // odometer, last axis fastest
    while (a > 0 && ++index[a - 1] == axes[a - 1].second.size()) index[--a] = 0;
    if (a == 0) break;
  }
}

FigureSpec read_figure(const TableReader& r) {
  FigureSpec f;
  f.kind = r.string("kind", "", true);
  static const std::set<std::string> kinds{"pi", "Y", "lacey", "series", "fit", "particles", "table"};
  if (!kinds.count(f.kind))
    r.fail(r.key("kind"), "= \"" + f.kind + "\": must be one of pi, Y, lacey, series, fit, particles, table");
  if (f.kind == "pi" || f.kind == "lacey") r.allow_only({"name", "kind", "title", "runs"});
  if (f.kind == "series") r.allow_only({"name", "kind", "title", "runs", "column"});
  if (f.kind == "Y") r.allow_only({"name", "kind", "title", "runs", "columns"});
  if (f.kind == "fit") r.allow_only({"name", "kind", "title", "runs", "x"});
  if (f.kind == "particles") r.allow_only({"name", "kind", "title", "runs", "times"});
  if (f.kind == "table") r.allow_only({"name", "kind", "title", "runs", "rows", "columns"});
  f.name = r.string("name", "", true);
  if (!valid_name(f.name))
    r.fail(r.key("name"), "'" + f.name + "': use letters, digits, '_', '-', '.' (it names files)");
  f.title = r.string("title", "");
  f.runs = r.strings("runs");
  if (f.runs.empty()) r.fail(r.key("runs"), "required: a non-empty list of run names");
  if (f.kind == "Y") {
    f.columns = r.strings("columns");
    for (const auto& c : f.columns)
      if (c != "small" && c != "large" && c != "all")
        r.fail(r.key("columns"), "'" + c + "': must be small, large or all");
  }
  if (f.kind == "series") {
    f.column = r.string("column", "", true);
    const std::vector<std::string>& names = timeseries_column_names();
    if (f.column == "t" || std::find(names.begin(), names.end(), f.column) == names.end()) {
      std::string allowed;
      for (const std::string& n : names)
        if (n != "t") allowed += (allowed.empty() ? "" : ", ") + n;
      r.fail(r.key("column"), "= \"" + f.column + "\": not a /timeseries column (allowed: " + allowed + ")");
    }
  }
  if (f.kind == "fit") f.x = r.string("x", "", true);
  if (f.kind == "particles") {
    f.times = r.numbers("times");
    if (f.runs.size() != 1) r.fail(r.key("runs"), "a particles figure shows one run");
  }
  if (f.kind == "table") {
    f.row_key = r.string("rows", "", true);
    f.column_key = r.string("columns", "", true);
  }
  return f;
}

template <class Fn>
void for_each_table_in_array(const TableReader& root, const char* k, Fn fn) {
  const toml::node* n = root.get(k);
  if (!n) return;
  const auto* a = n->as_array();
  if (!a) root.fail(k, "must be an array of tables ([[" + std::string(k) + "]])");
  for (std::size_t i = 0; i < a->size(); ++i) {
    const std::string where = std::string(k) + "[" + std::to_string(i) + "]";
    const auto* t = (*a)[i].as_table();
    if (!t) root.fail(where, "must be a table ([[" + std::string(k) + "]])");
    fn(TableReader(*t, where, root.origin()));
  }
}

}  // namespace

Override parse_override_text(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set", "study error: --set '" + text + "': expected table.key=value (e.g. time.duration=10)");
  return {text.substr(0, eq), text.substr(eq + 1)};
}

std::string sweep_run_name(const std::string& sweep, const std::vector<std::string>& value_texts) {
  std::string name = sweep;
  for (const std::string& v : value_texts) {
    name += "_";
    for (char c : v)
      if (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-') name += c;
  }
  return name;
}

StudySpec parse_study(const std::string& text, const std::string& origin, const std::string& folder) {
  toml::table root;
  try {
    root = toml::parse(text, std::string_view(origin));
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw InputError("", "study error: " + origin + ":" + std::to_string(b.line) + ":" + std::to_string(b.column) +
                             ": invalid TOML: " + std::string(e.description()));
  }
  const TableReader top(root, "", origin);
  top.allow_only({"study", "settle", "run", "sweep", "figure", "slurm"});
  StudySpec s;
  s.file = origin;
  s.name = std::filesystem::path(origin).stem().string();
  if (const toml::node* n = root.get("study")) {
    if (!n->is_table()) top.fail("study", "must be a table ([study])");
    const TableReader r(*n->as_table(), "study", origin);
    r.allow_only({"name", "scene", "set", "members"});
    s.name = r.string("name", s.name);
    s.members = r.count("members", 1);
    if (!valid_name(s.name)) r.fail(r.key("name"), "'" + s.name + "': use letters, digits, '_', '-', '.'");
    const std::string scene = r.string("scene", "");
    if (!scene.empty()) {
      std::filesystem::path p(scene);
      if (p.is_relative()) p = std::filesystem::path(folder) / p;
      s.scene_file = std::filesystem::absolute(p).lexically_normal().string();
    }
    s.base = overrides_of(r, "set");
  }
  if (const toml::node* n = root.get("settle")) {
    if (!n->is_table()) top.fail("settle", "must be a table ([settle])");
    const TableReader r(*n->as_table(), "settle", origin);
    r.allow_only({"set"});
    s.settle = overrides_of(r, "set");
  }
  if (const toml::node* n = root.get("slurm")) {
    if (!n->is_table()) top.fail("slurm", "must be a table ([slurm])");
    const TableReader r(*n->as_table(), "slurm", origin);
    r.allow_only({"time", "memory", "partition", "account", "signal", "setup"});
    for (const char* k : {"time", "memory", "partition", "account"})
      if (r.get(k)) set_slurm_setting(s.slurm, k, r.string(k, ""), r.key(k), "in " + origin);
    if (const toml::node* n = r.get("signal")) {
      if (!n->is_integer()) r.fail(r.key("signal"), "= " + show(*n) + ": must be a whole number of seconds");
      set_slurm_setting(s.slurm, "signal", std::to_string(n->as_integer()->get()), r.key("signal"), "in " + origin);
    }
    for (const std::string& line : r.strings("setup"))
      set_slurm_setting(s.slurm, "setup", line, r.key("setup"), "in " + origin);
  }
  for_each_table_in_array(top, "run", [&](const TableReader& r) {
    r.allow_only({"name", "set", "members", "continues"});
    RunSpec run;
    run.name = r.string("name", "", true);
    if (!valid_name(run.name))
      r.fail(r.key("name"), "'" + run.name + "': use letters, digits, '_', '-', '.' (it names files)");
    run.overrides = overrides_of(r, "set");
    run.members = r.count("members", 0);
    run.continues = r.string("continues", "");
    if (!run.continues.empty()) {
      for (const Override& o : run.overrides)
        if (!restart_may_change(o.key))
          r.fail(r.key("set") + "." + o.key,
                 "a run that continues another may change only time.duration, output.checkpoint_interval and the "
                 "guard.* limits (it is a restart of that run's end checkpoint)");
      bool longer = false;
      for (const Override& o : run.overrides) longer = longer || o.key == "time.duration";
      if (!longer) r.fail(r.key("set"), "a run that continues another needs its later time.duration");
    }
    s.runs.push_back(std::move(run));
  });
  for_each_table_in_array(top, "sweep", [&](const TableReader& r) { expand_sweep(r, s.runs); });
  if (s.runs.empty()) top.fail("run", "the study has no runs (give [[run]] or [[sweep]] tables)");
  std::set<std::string> names;
  for (const RunSpec& run : s.runs)
    if (!names.insert(run.name).second)
      top.fail("run", "the run name '" + run.name + "' is used twice (a [[run]] name or a sweep's expansion)");
  for (std::size_t i = 0; i < s.runs.size(); ++i) {
    const RunSpec& run = s.runs[i];
    if (run.continues.empty()) continue;
    const auto base =
        std::find_if(s.runs.begin(), s.runs.end(), [&](const RunSpec& b) { return b.name == run.continues; });
    const std::string where = "run." + run.name + ".continues";
    if (base == s.runs.end()) top.fail(where, "'" + run.continues + "' is not a run of this study");
    if (!base->continues.empty())
      top.fail(where, "'" + run.continues + "' continues another run itself; continue that one's base instead");
    const int base_members = base->members > 0 ? base->members : s.members;
    const int members = run.members > 0 ? run.members : base_members;
    if (members > base_members)
      top.fail(where, "members = " + std::to_string(members) + ": '" + run.continues + "' has only " +
                          std::to_string(base_members) + " to continue");
  }
  for_each_table_in_array(top, "figure", [&](const TableReader& r) {
    FigureSpec f = read_figure(r);
    for (const std::string& run : f.runs)
      if (!names.count(run)) r.fail(r.key("runs"), "'" + run + "' is not a run of this study");
    s.figures.push_back(std::move(f));
  });
  return s;
}

StudySpec load_study_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("study", "study error: cannot read the study file '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_study(text.str(), path, std::filesystem::path(path).parent_path().string());
}

}  // namespace granmix::study
