// The scene format's key table (scene_keys.hpp).
#include "scene_keys.hpp"

#include "toml_text.hpp"

#include <array>
#include <utility>

namespace granmix::scene_detail {

namespace {

using Text = std::optional<std::string>;

// How a value is written.
const auto as_number = [](double x) -> Text { return format_double(x); };
const auto as_integer = [](auto n) -> Text { return std::to_string(n); };
const auto as_string = [](const std::string& s) -> Text { return quote(s); };
const auto as_name = [](auto e) -> Text { return quote(to_string(e)); };
const auto as_list = [](const auto& a) -> Text {
  std::string out = "[";
  for (std::size_t i = 0; i < a.size(); ++i) out += (i ? ", " : "") + format_double(a[i]);
  return out + "]";
};
// A number, or the word that stands for "no number" (dt = "auto", max_force = "none").
Text number_or(bool word, double x, const char* w) { return word ? quote(w) : format_double(x); }

//! A key of the members get(s), always written as write(get(s)).
template <class Get, class Write>
SceneKey key(const char* table, const char* name, Get get, Write write) {
  return {table, name, [get, write](const Scene& s) { return write(get(s)); },
          [get](const Scene& a, const Scene& b) { return get(a) == get(b); }};
}

//! A key that only some scenes have: written where has(s).
template <class Has, class Get, class Write>
SceneKey key_where(const char* table, const char* name, Has has, Get get, Write write) {
  return {table, name, [has, get, write](const Scene& s) { return has(s) ? write(get(s)) : Text(); },
          [get](const Scene& a, const Scene& b) { return get(a) == get(b); }};
}

//! A [stirrer] key: get reads the bar's spec; a scene without a bar has none of them.
template <class Get, class Write>
SceneKey stirrer_key(const char* name, Get get, Write write) {
  auto member = [get](const Scene& s) {
    std::optional<decltype(get(*s.stirrer))> m;  // emplace: a member that is itself optional nests
    if (s.stirrer) m.emplace(get(*s.stirrer));
    return m;
  };
  return {"stirrer", name,
          [member, write](const Scene& s) {
            const auto m = member(s);
            return m ? write(*m) : Text();
          },
          [member](const Scene& a, const Scene& b) { return member(a) == member(b); }};
}

//! The keys [material] and [wall_material] share.
void add_surface_keys(std::vector<SceneKey>& keys, const char* table, const SurfaceMaterial& (*of)(const Scene&)) {
  for (const auto& [name, member] : {std::pair{"youngs_modulus", &SurfaceMaterial::youngs_modulus},
                                     std::pair{"poisson_ratio", &SurfaceMaterial::poisson_ratio},
                                     std::pair{"shear_modulus", &SurfaceMaterial::shear_modulus},
                                     std::pair{"damping_normal", &SurfaceMaterial::damping_normal},
                                     std::pair{"damping_tangential", &SurfaceMaterial::damping_tangential},
                                     std::pair{"friction", &SurfaceMaterial::friction}}) {
    keys.push_back(key(
        table, name, [of, m = member](const Scene& s) { return of(s).*m; }, as_number));
  }
}

// The table reads as one key per line (clang-format would break each call before its arguments).
// clang-format off
std::vector<SceneKey> make_table() {
  const auto from_file = [](const Scene& s) { return !s.particles.file.empty(); };
  const auto generated = [](const Scene& s) { return s.particles.file.empty(); };
  std::vector<SceneKey> k = {
      key("domain", "min", [](const Scene& s) { return s.domain.min; }, as_list),
      key("domain", "max", [](const Scene& s) { return s.domain.max; }, as_list),
      key("domain", "walls", [](const Scene& s) { return s.domain.walls; },
          [](const std::array<bool, 6>& walls) -> Text {
            std::string out = "[";
            for (std::size_t w = 0; w < walls.size(); ++w)
              if (walls[w]) out += (out.size() > 1 ? ", " : "") + quote(kWallNames[w]);
            return out + "]";
          }),
      stirrer_key("size", [](const StirrerSpec& b) { return b.size; }, as_list),
      stirrer_key("start", [](const StirrerSpec& b) { return b.start; }, as_list),
      stirrer_key("stroke", [](const StirrerSpec& b) { return b.stroke; }, as_number),
      stirrer_key("period", [](const StirrerSpec& b) { return b.period; }, as_number),
      stirrer_key("max_force", [](const StirrerSpec& b) { return b.max_force; },
                  [](const std::optional<double>& f) { return number_or(!f, f.value_or(0), "none"); }),
      key_where("particles", "count", generated, [](const Scene& s) { return s.particles.count; }, as_integer),
      key_where("particles", "radius_min", generated, [](const Scene& s) { return s.particles.radius_min; }, as_number),
      key_where("particles", "radius_max", generated, [](const Scene& s) { return s.particles.radius_max; }, as_number),
      key_where("particles", "distribution", generated, [](const Scene& s) { return s.particles.distribution; },
                as_name),
      key_where("particles", "seed", generated, [](const Scene& s) { return s.particles.seed; }, as_integer),
      key_where("particles", "file", from_file, [](const Scene& s) { return s.particles.file; }, as_string),
      key("material", "density", [](const Scene& s) { return s.material.density; }, as_number),
  };
  add_surface_keys(k, "material", [](const Scene& s) -> const SurfaceMaterial& { return s.material; });
  add_surface_keys(k, "wall_material", [](const Scene& s) -> const SurfaceMaterial& { return s.wall_material; });
  k.insert(k.end(), {
      key("contact", "normal", [](const Scene& s) { return s.contact_normal; }, as_name),
      key("contact", "tangential_start", [](const Scene& s) { return s.contact_tangential_start; }, as_name),
      key("integrator", "scheme", [](const Scene& s) { return s.integrator.scheme; }, as_name),
      key("integrator", "skin", [](const Scene& s) { return s.integrator.skin; }, as_number),
      key("time", "dt", [](const Scene& s) { return std::pair(s.time.dt_auto, s.time.dt); },
          [](const std::pair<bool, double>& dt) { return number_or(dt.first, dt.second, "auto"); }),
      key("time", "dt_safety", [](const Scene& s) { return s.time.dt_safety; }, as_number),
      key("time", "dt_check", [](const Scene& s) { return s.time.dt_check; }, as_name),
      key("time", "duration", [](const Scene& s) { return s.time.duration; }, as_number),
      key("time", "settle", [](const Scene& s) { return s.time.settle; }, as_number),
      key("time", "resettle", [](const Scene& s) { return s.time.resettle; }, as_number),
      key("physics", "gravity", [](const Scene& s) { return s.gravity; }, as_list),
      key("output", "file", [](const Scene& s) { return s.output.file; }, as_string),
      key("output", "snapshot_interval", [](const Scene& s) { return s.output.snapshot_interval; }, as_number),
      key("output", "timeseries_interval", [](const Scene& s) { return s.output.timeseries_interval; }, as_number),
      key("output", "checkpoint_interval", [](const Scene& s) { return s.output.checkpoint_interval; }, as_number),
      key("analysis", "rv", [](const Scene& s) { return s.analysis.rv; }, as_number),
      key("analysis", "window", [](const Scene& s) { return s.analysis.window; }, as_list),
      key("analysis", "exclude_stroke_ends", [](const Scene& s) { return s.analysis.exclude_stroke_ends; }, as_number),
      key("guard", "max_overlap", [](const Scene& s) { return s.guard.max_overlap; }, as_number),
      key("guard", "max_speed", [](const Scene& s) { return std::pair(s.guard.max_speed_auto, s.guard.max_speed); },
          [](const std::pair<bool, double>& v) { return number_or(v.first, v.second, "auto"); }),
      key("guard", "energy_jump", [](const Scene& s) { return s.guard.energy_jump; }, as_number),
      key("ensemble", "velocity_perturbation", [](const Scene& s) { return s.ensemble.velocity_perturbation; },
          as_number),
      key("ensemble", "member", [](const Scene& s) { return s.ensemble.member; }, as_integer),
  });
  return k;
}
// clang-format on

}  // namespace

const std::vector<SceneKey>& scene_key_table() {
  static const std::vector<SceneKey> table = make_table();
  return table;
}

}  // namespace granmix::scene_detail
