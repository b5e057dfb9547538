// The scene parser: TOML text + overrides -> validated, fully resolved Scene.
// Order of work: syntax, overrides, then every table and key against the schema (so a typo
// is reported as a typo, not as a missing key), then types, ranges and combinations.
#include "input_error.hpp"
#include "scene.hpp"
#include "scene_keys.hpp"
#include "toml_text.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace granmix {

namespace {

using scene_detail::format_double;
using scene_detail::show;

struct TableSchema {
  const char* name;
  std::vector<const char*> keys;
};

//! The tables and their keys, in the format's order (from the key table, scene_keys.hpp).
const std::vector<TableSchema>& schema() {
  static const std::vector<TableSchema> s = [] {
    std::vector<TableSchema> tables;
    for (const scene_detail::SceneKey& k : scene_detail::scene_key_table()) {
      if (tables.empty() || std::string_view(tables.back().name) != k.table) tables.push_back({k.table, {}});
      tables.back().keys.push_back(k.key);
    }
    return tables;
  }();
  return s;
}

// The particle generator's keys: overriding particles.file drops them from the base scene,
// overriding one of them drops the base's particles.file (the two sources exclude each other).
const std::vector<std::string> kGeneratorKeys = {"count", "radius_min", "radius_max", "distribution", "seed"};

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string allowed_list(const std::vector<const char*>& names, const std::string& given) {
  std::string out = "allowed: ";
  std::string best;
  std::size_t best_d = 3;  // suggest only close misspellings
  for (std::size_t i = 0; i < names.size(); ++i) {
    out += (i ? ", " : "") + std::string(names[i]);
    const std::size_t d = edit_distance(given, names[i]);
    if (d < best_d) {
      best_d = d;
      best = names[i];
    }
  }
  if (!best.empty() && !given.empty()) out += "; did you mean '" + best + "'?";
  return out;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

//! Typed, range-checked access to the document; every failure names key, value and rule.
class Reader {
 public:
  Reader(const toml::table& root, std::string origin, std::map<std::string, std::string> overridden)
      : root_(root), origin_(std::move(origin)), overridden_(std::move(overridden)) {}

  [[noreturn]] void fail(const std::string& key, const toml::node* value, const std::string& what) const {
    std::string msg = "scene error: " + key;
    if (value) msg += " = " + show(*value);
    msg += ": " + what;
    msg += where(key);
    throw InputError(key, msg);
  }

  const toml::table* table(const std::string& t) const { return root_[t].as_table(); }
  const toml::node* find(const std::string& t, const std::string& k) const {
    const toml::table* tab = table(t);
    return tab ? tab->get(k) : nullptr;
  }
  bool has(const std::string& t, const std::string& k) const { return find(t, k) != nullptr; }
  const toml::node* node(const std::string& t, const std::string& k) const {
    const toml::node* n = find(t, k);
    if (!n) fail(t + "." + k, nullptr, "missing (required)");
    return n;
  }

  double number_of(const std::string& key, const toml::node& n) const {
    double x = 0;
    if (const auto* i = n.as_integer())
      x = static_cast<double>(i->get());
    else if (const auto* f = n.as_floating_point())
      x = f->get();
    else
      fail(key, &n, "expected a number");
    if (!std::isfinite(x)) fail(key, &n, "must be finite");
    return x;
  }
  double number(const std::string& t, const std::string& k) const { return number_of(t + "." + k, *node(t, k)); }
  double number(const std::string& t, const std::string& k, double def) const { return has(t, k) ? number(t, k) : def; }

  std::int64_t integer(const std::string& t, const std::string& k) const {
    const toml::node* n = node(t, k);
    const auto* i = n->as_integer();
    if (!i) fail(t + "." + k, n, "expected an integer");
    return i->get();
  }

  std::string text(const std::string& t, const std::string& k) const {
    const toml::node* n = node(t, k);
    const auto* s = n->as_string();
    if (!s) fail(t + "." + k, n, "expected a string");
    return s->get();
  }
  std::string text(const std::string& t, const std::string& k, const std::string& def) const {
    return has(t, k) ? text(t, k) : def;
  }

  template <std::size_t N>
  std::array<double, N> numbers(const std::string& t, const std::string& k) const {
    const toml::node* n = node(t, k);
    const auto* a = n->as_array();
    const std::string shape = "expected an array of " + std::to_string(N) + " numbers";
    if (!a || a->size() != N) fail(t + "." + k, n, shape);
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i) {
      const toml::node& e = (*a)[i];
      if (!e.is_number()) fail(t + "." + k, n, shape);
      out[i] = e.is_integer() ? static_cast<double>(e.as_integer()->get()) : e.as_floating_point()->get();
      if (!std::isfinite(out[i])) fail(t + "." + k, n, "every element must be finite");
    }
    return out;
  }
  template <std::size_t N>
  std::array<double, N> numbers(const std::string& t, const std::string& k, const std::array<double, N>& def) const {
    return has(t, k) ? numbers<N>(t, k) : def;
  }

  //! A value that must be one of `names`; returns its index.
  std::size_t choice(const std::string& t, const std::string& k, const std::vector<const char*>& names,
                     std::size_t def) const {
    if (!has(t, k)) return def;
    const std::string v = text(t, k);
    for (std::size_t i = 0; i < names.size(); ++i)
      if (v == names[i]) return i;
    fail(t + "." + k, find(t, k), allowed_list(names, v));
  }

  //! Fails with a range message unless ok.
  void check(bool ok, const std::string& t, const std::string& k, const std::string& rule) const {
    if (!ok) fail(t + "." + k, find(t, k), rule);
  }

  bool overridden(const std::string& key) const { return overridden_.count(key) != 0; }

 private:
  //! Where a key came from: an override (also one that created the key's table) or the text.
  std::string where(const std::string& key) const {
    auto o = overridden_.find(key);
    if (o == overridden_.end())
      o = std::find_if(overridden_.begin(), overridden_.end(),
                       [&](const auto& kv) { return kv.first.compare(0, key.size() + 1, key + ".") == 0; });
    if (o != overridden_.end()) return " (from override '" + o->second + "')";
    return " (in " + origin_ + ")";
  }

  const toml::table& root_;
  std::string origin_;
  std::map<std::string, std::string> overridden_;  // key -> override text
};

//! Rejects unknown tables and keys before anything is read.
void check_schema(const toml::table& root, const Reader& r) {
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
  bool file_set = set.count("particles.file") != 0, generator_set = false;
  for (const auto& g : kGeneratorKeys) generator_set = generator_set || set.count("particles." + g) != 0;
  if (auto* p = root["particles"].as_table()) {
    if (file_set && !generator_set)
      for (const auto& g : kGeneratorKeys) p->erase(g);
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

const std::vector<const char*> kLawNames = {"hooke", "hertz"};
const std::vector<const char*> kDistributionNames = {"uniform", "uniform_volume"};
const std::vector<const char*> kSchemeNames = {"gear6", "verlet"};
const std::vector<const char*> kTangentialStartNames = {"step", "touch"};
const std::vector<const char*> kDtCheckNames = {"refuse", "warn", "off"};

void read_domain(const Reader& r, Scene& s) {
  s.domain.min = r.numbers<3>("domain", "min");
  s.domain.max = r.numbers<3>("domain", "max");
  for (int a = 0; a < 3; ++a)
    r.check(s.domain.max[a] > s.domain.min[a], "domain", "max",
            std::string("must exceed domain.min on every axis (axis ") + "xyz"[a] + ": " +
                format_double(s.domain.max[a]) + " <= " + format_double(s.domain.min[a]) + ")");
  if (!r.has("domain", "walls")) {
    s.domain.walls = {true, true, true, false, true, true};  // the paper's open-top box
    return;
  }
  const toml::node* n = r.node("domain", "walls");
  const auto* a = n->as_array();
  std::vector<const char*> names(kWallNames.begin(), kWallNames.end());
  if (!a) r.fail("domain.walls", n, "expected an array of wall names (" + allowed_list(names, "") + ")");
  s.domain.walls = {};
  for (const toml::node& e : *a) {
    const auto* str = e.as_string();
    if (!str) r.fail("domain.walls", n, "expected an array of wall names (" + allowed_list(names, "") + ")");
    const auto it = std::find_if(names.begin(), names.end(), [&](const char* w) { return str->get() == w; });
    if (it == names.end())
      r.fail("domain.walls", n, "unknown wall " + show(e) + "; " + allowed_list(names, str->get()));
    const auto k = static_cast<std::size_t>(it - names.begin());
    if (s.domain.walls[k]) r.fail("domain.walls", n, "wall " + show(e) + " is listed twice");
    s.domain.walls[k] = true;
  }
}

void read_stirrer(const Reader& r, Scene& s) {
  if (!r.table("stirrer")) return;
  StirrerSpec b;
  b.size = r.numbers<2>("stirrer", "size");
  b.start = r.numbers<2>("stirrer", "start");
  b.stroke = r.number("stirrer", "stroke");
  b.period = r.number("stirrer", "period");
  r.check(b.size[0] > 0 && b.size[1] > 0, "stirrer", "size", "both extents must be > 0");
  r.check(b.stroke >= 0, "stirrer", "stroke", "must be >= 0");
  r.check(b.period > 0, "stirrer", "period", "must be > 0");
  if (r.has("stirrer", "max_force")) {
    const toml::node* n = r.node("stirrer", "max_force");
    const char* expected = "expected a number > 0 [N] or \"none\" (the rigid drive)";
    if (const auto* str = n->as_string()) {
      if (str->get() != "none") r.fail("stirrer.max_force", n, expected);
    } else {
      if (!n->is_number()) r.fail("stirrer.max_force", n, expected);
      b.max_force = r.number("stirrer", "max_force");
      r.check(*b.max_force > 0 && std::isfinite(*b.max_force), "stirrer", "max_force",
              "must be > 0 and finite [N] (or \"none\": the rigid drive)");
    }
  }
  const auto& lo = s.domain.min;
  const auto& hi = s.domain.max;
  // A tolerance of a nanometre per metre keeps a bar exactly flush with a wall legal.
  const double tol_x = 1e-9 * (hi[0] - lo[0]), tol_y = 1e-9 * (hi[1] - lo[1]);
  const std::string range_x = "domain x in [" + format_double(lo[0]) + ", " + format_double(hi[0]) + "]";
  const std::string range_y = "domain y in [" + format_double(lo[1]) + ", " + format_double(hi[1]) + "]";
  r.check(b.start[0] >= lo[0] - tol_x && b.start[1] >= lo[1] - tol_y && b.start[0] < hi[0] && b.start[1] < hi[1],
          "stirrer", "start", "the bar's corner must lie inside the domain (" + range_x + ", " + range_y + ")");
  r.check(b.start[1] + b.size[1] <= hi[1] + tol_y, "stirrer", "size",
          "the bar reaches y = " + format_double(b.start[1] + b.size[1]) + ", outside " + range_y);
  r.check(b.start[0] + b.size[0] <= hi[0] + tol_x, "stirrer", "size",
          "the bar reaches x = " + format_double(b.start[0] + b.size[0]) + ", outside " + range_x);
  r.check(b.start[0] + b.size[0] + b.stroke <= hi[0] + tol_x, "stirrer", "stroke",
          "at the end of the stroke the bar reaches x = " + format_double(b.start[0] + b.size[0] + b.stroke) +
              ", outside " + range_x);
  s.stirrer = b;
}

void read_particles(const Reader& r, Scene& s) {
  ParticlesSpec& p = s.particles;
  if (r.has("particles", "file")) {
    for (const auto& g : kGeneratorKeys)
      r.check(!r.has("particles", g), "particles", g,
              "cannot be combined with particles.file (the bed comes from the file; remove one of the two)");
    p.file = r.text("particles", "file");
    r.check(!p.file.empty(), "particles", "file", "must be a non-empty path");
    return;
  }
  p.count = r.integer("particles", "count");
  // About 2.3 kB per particle at the loose insertion packing (measured: 454 MB for 200000; a
  // settled bed's longer Verlet rows need more): 1e6 particles are 2-3 GB.
  r.check(p.count >= 1 && p.count <= 1'000'000, "particles", "count", "must be in [1, 1000000]");
  p.radius_min = r.number("particles", "radius_min");
  p.radius_max = r.number("particles", "radius_max");
  r.check(p.radius_min > 0, "particles", "radius_min", "must be > 0");
  r.check(p.radius_max >= p.radius_min, "particles", "radius_max",
          "must be >= particles.radius_min = " + format_double(p.radius_min));
  double smallest = s.domain.max[0] - s.domain.min[0];
  for (int a = 1; a < 3; ++a) smallest = std::min(smallest, s.domain.max[a] - s.domain.min[a]);
  r.check(2 * p.radius_max < smallest, "particles", "radius_max",
          "the largest particle's diameter must be below the domain's smallest extent " + format_double(smallest));
  p.distribution = static_cast<Distribution>(r.choice("particles", "distribution", kDistributionNames, 0));
  if (r.has("particles", "seed")) {
    const std::int64_t seed = r.integer("particles", "seed");
    r.check(seed >= 0, "particles", "seed", "must be >= 0");
    p.seed = static_cast<std::uint64_t>(seed);
  }
}

//! The keys shared by [material] and [wall_material]; missing keys take `def`'s values.
SurfaceMaterial read_surface(const Reader& r, const std::string& t, const SurfaceMaterial* def) {
  auto get = [&](const char* k, double fallback) { return def ? r.number(t, k, fallback) : r.number(t, k); };
  SurfaceMaterial m;
  m.youngs_modulus = get("youngs_modulus", def ? def->youngs_modulus : 0);
  m.poisson_ratio = get("poisson_ratio", def ? def->poisson_ratio : 0);
  m.shear_modulus = get("shear_modulus", def ? def->shear_modulus : 0);
  m.damping_normal = get("damping_normal", def ? def->damping_normal : 0);
  m.damping_tangential = get("damping_tangential", def ? def->damping_tangential : 0);
  m.friction = get("friction", def ? def->friction : 0);
  r.check(m.youngs_modulus > 0, t, "youngs_modulus", "must be > 0");
  r.check(m.poisson_ratio > -1 && m.poisson_ratio < 0.5, t, "poisson_ratio", "must be in (-1, 0.5)");
  r.check(m.shear_modulus > 0, t, "shear_modulus", "must be > 0");
  r.check(m.damping_normal >= 0, t, "damping_normal", "must be >= 0");
  r.check(m.damping_tangential >= 0, t, "damping_tangential", "must be >= 0");
  r.check(m.friction >= 0, t, "friction", "must be >= 0");
  return m;
}

void read_time_and_output(const Reader& r, Scene& s) {
  TimeSpec& t = s.time;
  if (r.has("time", "dt")) {
    const toml::node* n = r.node("time", "dt");
    if (const auto* str = n->as_string()) {
      if (str->get() != "auto") r.fail("time.dt", n, "expected a number > 0 [s] or \"auto\"");
      t.dt_auto = true;
      t.dt = 0;
    } else {
      if (!n->is_number()) r.fail("time.dt", n, "expected a number > 0 [s] or \"auto\"");
      t.dt_auto = false;
      t.dt = r.number("time", "dt");
      r.check(t.dt > 0, "time", "dt", "must be > 0 (or \"auto\")");
    }
  }
  t.dt_safety = r.number("time", "dt_safety", default_dt_safety(s.integrator.scheme));
  r.check(t.dt_safety > 0 && t.dt_safety <= 1, "time", "dt_safety", "must be in (0, 1]");
  t.dt_check = static_cast<DtCheck>(r.choice("time", "dt_check", kDtCheckNames, 0));
  t.duration = r.number("time", "duration", t.duration);
  r.check(t.duration >= 0, "time", "duration", "must be >= 0 (0: only settle the bed)");
  t.settle = r.number("time", "settle", t.settle);
  r.check(t.settle >= 0, "time", "settle", "must be >= 0");
  t.resettle = r.number("time", "resettle", t.resettle);
  r.check(t.resettle >= 0 && std::isfinite(t.resettle), "time", "resettle", "must be >= 0 (0: never re-settle)");

  OutputSpec& o = s.output;
  o.file = r.text("output", "file", o.file);
  r.check(!o.file.empty(), "output", "file", "must be a non-empty path");
  const char* intervals[] = {"snapshot_interval", "timeseries_interval", "checkpoint_interval"};
  double* values[] = {&o.snapshot_interval, &o.timeseries_interval, &o.checkpoint_interval};
  for (int i = 0; i < 3; ++i) {
    *values[i] = r.number("output", intervals[i], *values[i]);
    r.check(*values[i] > 0, "output", intervals[i], "must be > 0");
    r.check(t.dt_auto || *values[i] >= t.dt, "output", intervals[i],
            "must be >= time.dt = " + format_double(t.dt) + " (one sample per step at most)");
  }
}

void read_ensemble(const Reader& r, EnsembleSpec& e) {
  e.velocity_perturbation = r.number("ensemble", "velocity_perturbation", e.velocity_perturbation);
  r.check(e.velocity_perturbation >= 0 && e.velocity_perturbation <= kMaxVelocityPerturbation, "ensemble",
          "velocity_perturbation",
          "must be in [0, " + format_double(kMaxVelocityPerturbation) + "] m/s (a perturbation, 0 = none)");
  if (r.has("ensemble", "member")) {
    const std::int64_t member = r.integer("ensemble", "member");
    r.check(member >= 0, "ensemble", "member", "must be >= 0");
    e.member = static_cast<std::uint64_t>(member);
  }
}

void read_guard(const Reader& r, GuardSpec& g) {
  g.max_overlap = r.number("guard", "max_overlap", g.max_overlap);
  // Up to 2: below it the contact point (the middle of the overlap) stays inside both spheres
  // for every pair of radii (equal radii reach the bound first), so the contact geometry holds.
  r.check(g.max_overlap > 0 && g.max_overlap <= 2, "guard", "max_overlap",
          "must be in (0, 2] (a fraction of the reduced radius)");
  if (r.has("guard", "max_speed")) {
    const toml::node* n = r.node("guard", "max_speed");
    if (const auto* str = n->as_string()) {
      if (str->get() != "auto") r.fail("guard.max_speed", n, "expected a number >= 0 [m/s] (0 = off) or \"auto\"");
      g.max_speed_auto = true;
      g.max_speed = 0;
    } else {
      if (!n->is_number()) r.fail("guard.max_speed", n, "expected a number >= 0 [m/s] (0 = off) or \"auto\"");
      g.max_speed_auto = false;
      g.max_speed = r.number("guard", "max_speed");
      r.check(g.max_speed >= 0, "guard", "max_speed", "must be >= 0 [m/s] (0 = off) or \"auto\"");
    }
  }
  g.energy_jump = r.number("guard", "energy_jump", g.energy_jump);
  r.check(g.energy_jump == 0 || g.energy_jump > 1, "guard", "energy_jump", "must be 0 (off) or > 1");
}

Scene read_scene(const Reader& r) {
  Scene s;
  read_domain(r, s);
  read_stirrer(r, s);
  read_particles(r, s);

  s.material.density = r.number("material", "density");
  r.check(s.material.density > 0, "material", "density", "must be > 0");
  static_cast<SurfaceMaterial&>(s.material) = read_surface(r, "material", nullptr);
  s.wall_material = read_surface(r, "wall_material", &s.material);

  s.contact_normal = static_cast<NormalLaw>(r.choice("contact", "normal", kLawNames, 0));
  s.contact_tangential_start =
      static_cast<TangentialStart>(r.choice("contact", "tangential_start", kTangentialStartNames, 0));
  s.integrator.scheme = static_cast<IntegratorScheme>(r.choice("integrator", "scheme", kSchemeNames, 0));
  s.integrator.skin = r.number("integrator", "skin", s.integrator.skin);
  double smallest = s.domain.max[0] - s.domain.min[0];
  for (int a = 1; a < 3; ++a) smallest = std::min(smallest, s.domain.max[a] - s.domain.min[a]);
  r.check(s.integrator.skin >= 0 && s.integrator.skin < smallest, "integrator", "skin",
          "must be in [0, " + format_double(smallest) + ") (the domain's smallest extent)");

  read_time_and_output(r, s);
  s.gravity = r.numbers<3>("physics", "gravity", s.gravity);

  s.analysis.rv = r.number("analysis", "rv", s.analysis.rv);
  r.check(s.analysis.rv > 0, "analysis", "rv", "must be > 0");
  s.analysis.window = r.numbers<2>("analysis", "window", {0.0, s.time.duration});
  r.check(s.analysis.window[0] >= 0, "analysis", "window", "t1 must be >= 0");
  // A settle-only scene (duration 0) has no stirring to analyse: its default window is empty.
  if (s.time.duration > 0 || r.has("analysis", "window"))
    r.check(s.analysis.window[1] > s.analysis.window[0], "analysis", "window", "must satisfy t1 < t2");
  s.analysis.exclude_stroke_ends = r.number("analysis", "exclude_stroke_ends", s.analysis.exclude_stroke_ends);
  if (s.stirrer && s.stirrer->stroke > 0)
    r.check(s.analysis.exclude_stroke_ends >= 0 && s.analysis.exclude_stroke_ends < 0.25 * s.stirrer->period,
            "analysis", "exclude_stroke_ends",
            "must be in [0, stirrer.period / 4) = [0, " + format_double(0.25 * s.stirrer->period) +
                ") s (the half-width around each stroke end; 0: none)");
  else
    r.check(s.analysis.exclude_stroke_ends == 0, "analysis", "exclude_stroke_ends",
            "must be 0: the scene has no moving stirrer, so no stroke ends");
  read_guard(r, s.guard);
  read_ensemble(r, s.ensemble);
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
  const Reader reader(root, origin, overridden);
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
