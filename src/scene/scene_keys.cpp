// The scene format's key table (scene_keys.hpp).
#include "scene_keys.hpp"

#include "toml_text.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <tuple>
#include <type_traits>
#include <utility>

namespace granmix::scene_detail {

namespace {

using Text = std::optional<std::string>;
//! A rule's verdict on a value: the rule's message where the value breaks it.
using Fault = std::optional<std::string>;

// ---- How a key's value is read from the document and written back, by its type.

struct Number {
  double read(const SceneReader& r, const char* t, const char* k) const { return r.number(t, k); }
  Text write(double x) const { return format_double(x); }
};

struct Integer {
  std::int64_t read(const SceneReader& r, const char* t, const char* k) const { return r.integer(t, k); }
  Text write(std::int64_t n) const { return std::to_string(n); }
};

//! An integer >= 0 (a seed).
struct Unsigned {
  std::uint64_t read(const SceneReader& r, const char* t, const char* k) const {
    const std::int64_t n = r.integer(t, k);
    r.check(n >= 0, t, k, "must be >= 0");
    return static_cast<std::uint64_t>(n);
  }
  Text write(std::uint64_t n) const { return std::to_string(n); }
};

struct Boolean {
  bool read(const SceneReader& r, const char* t, const char* k) const { return r.boolean(t, k); }
  Text write(bool b) const { return std::string(b ? "true" : "false"); }
};

struct String {
  std::string read(const SceneReader& r, const char* t, const char* k) const { return r.text(t, k); }
  Text write(const std::string& s) const { return quote(s); }
};

template <std::size_t N>
struct Numbers {
  std::array<double, N> read(const SceneReader& r, const char* t, const char* k) const { return r.numbers<N>(t, k); }
  Text write(const std::array<double, N>& a) const {
    std::string out = "[";
    for (std::size_t i = 0; i < N; ++i) out += (i ? ", " : "") + format_double(a[i]);
    return out + "]";
  }
};

//! One of an enum's values by its name (to_string), the names listed in the messages in the
//! order of `values`.
template <class E, std::size_t M>
struct Choice {
  std::array<E, M> values;
  E read(const SceneReader& r, const char* t, const char* k) const {
    std::vector<const char*> names;
    for (const E e : values) names.push_back(to_string(e));
    return values[r.choice(t, k, names)];
  }
  Text write(E e) const { return quote(to_string(e)); }
};

//! A number, or the word that stands for "no number" (time.dt = "auto"): read as the pair
//! (the word was given, the number; 0 with the word), the members behind it a std::tie.
struct NumberOrWord {
  const char* word;
  const char* expected;  //!< the message for a value that is neither
  std::pair<bool, double> read(const SceneReader& r, const char* t, const char* k) const {
    const toml::node* n = r.node(t, k);
    if (const auto* s = n->as_string()) {
      if (s->get() != word) r.fail(std::string(t) + "." + k, n, expected);
      return {true, 0.0};
    }
    if (!n->is_number()) r.fail(std::string(t) + "." + k, n, expected);
    return {false, r.number(t, k)};
  }
  template <class Pair>
  Text write(const Pair& v) const {
    return std::get<0>(v) ? quote(word) : format_double(std::get<1>(v));
  }
};

//! A number, or the word for none (stirrer.max_force = "none"), as an optional.
struct NumberOrNone {
  NumberOrWord number_or_word;
  std::optional<double> read(const SceneReader& r, const char* t, const char* k) const {
    const auto [none, x] = number_or_word.read(r, t, k);
    return none ? std::nullopt : std::optional<double>(x);
  }
  Text write(const std::optional<double>& x) const { return number_or_word.write(std::pair(!x, x.value_or(0))); }
};

//! domain.walls: a list of wall names (kWallNames), each at most once.
struct WallNames {
  std::array<bool, 6> read(const SceneReader& r, const char* t, const char* k) const {
    const std::string key = std::string(t) + "." + k;
    const std::vector<const char*> names(kWallNames.begin(), kWallNames.end());
    const std::string expected = "expected an array of wall names (" + allowed_list(names, "") + ")";
    const toml::node* n = r.node(t, k);
    const auto* a = n->as_array();
    if (!a) r.fail(key, n, expected);
    std::array<bool, 6> walls{};
    for (const toml::node& e : *a) {
      const auto* name = e.as_string();
      if (!name) r.fail(key, n, expected);
      const auto it = std::find_if(names.begin(), names.end(), [&](const char* w) { return name->get() == w; });
      if (it == names.end()) r.fail(key, n, "unknown wall " + show(e) + "; " + allowed_list(names, name->get()));
      const auto w = static_cast<std::size_t>(it - names.begin());
      if (walls[w]) r.fail(key, n, "wall " + show(e) + " is listed twice");
      walls[w] = true;
    }
    return walls;
  }
  Text write(const std::array<bool, 6>& walls) const {
    std::string out = "[";
    for (std::size_t w = 0; w < walls.size(); ++w)
      if (walls[w]) out += (out.size() > 1 ? ", " : "") + quote(kWallNames[w]);
    return out + "]";
  }
};

// ---- What a key's absence from the document means.

//! "missing (required)".
struct Required {};
//! The member keeps its value in a default-made Scene (scene.hpp).
struct Defaulted {};
//! The value of f(the scene read so far).
template <class F>
struct DefaultTo {
  F f;
};
template <class F>
DefaultTo<F> default_to(F f) {
  return {f};
}

// ---- Rules: a callable (value, scene, whether the document gives the key) -> Fault.

//! The rule that ok(value) (or ok(value, scene), or ok(value, scene, given)) holds; its
//! message a text or message(scene).
template <class Ok, class Message>
auto rule(Ok ok, Message message) {
  return [ok, message](const auto& v, const Scene& s, bool given) -> Fault {
    using V = decltype(v);
    bool holds;
    if constexpr (std::is_invocable_v<Ok, V, const Scene&, bool>)
      holds = ok(v, s, given);
    else if constexpr (std::is_invocable_v<Ok, V, const Scene&>)
      holds = ok(v, s);
    else
      holds = ok(v);
    if (holds) return std::nullopt;
    if constexpr (std::is_invocable_v<Message, const Scene&>)
      return std::string(message(s));
    else
      return std::string(message);
  };
}

// ---- The entries.

const char* const kBesideBedFile =
    "cannot be combined with particles.file (the bed comes from the file; remove one of the two)";

//! The key `k` of table `t`, of the Scene member member(s), read as `kind`.
template <class Kind, class Member, class Absent, class... Rules>
SceneKey make_key(KeyScope scope, const char* t, const char* k, Kind kind, Member member, Absent absent,
                  Rules... rules) {
  // Whether the scene read from the document has the key.
  const auto has_key = [scope, t, k](const SceneReader& r) {
    switch (scope) {
      case KeyScope::bar:
        return r.table("stirrer") != nullptr;
      case KeyScope::generated_bed:
        return !r.has("particles", "file");
      case KeyScope::bed_file:
        return r.has(t, k);
      case KeyScope::every_scene:
        break;
    }
    return true;
  };
  SceneKey key{t, k, scope, {}, {}, {}, {}};
  key.read = [=](const SceneReader& r, Scene& s) {
    const bool given = r.has(t, k);
    if (!has_key(r)) {
      if (scope == KeyScope::generated_bed) r.check(!given, t, k, kBesideBedFile);
      return;
    }
    if (scope == KeyScope::bar && !s.stirrer) s.stirrer.emplace();
    if constexpr (std::is_same_v<Absent, Required>) {
      member(s) = kind.read(r, t, k);
    } else {
      if (given)
        member(s) = kind.read(r, t, k);
      else if constexpr (!std::is_same_v<Absent, Defaulted>)
        member(s) = absent.f(std::as_const(s));
    }
  };
  key.check = [=](const SceneReader& r, const Scene& s) {
    if (!has_key(r)) return;
    const bool given = r.has(t, k);
    [[maybe_unused]] const auto apply = [&](const auto& one_rule) {
      if (const Fault f = one_rule(member(s), s, given)) r.check(false, t, k, *f);
    };
    (apply(rules), ...);  // in order: the first broken rule is the message
  };
  key.write = [=](const Scene& s) -> Text {
    const bool has = scope == KeyScope::bar             ? s.stirrer.has_value()
                     : scope == KeyScope::generated_bed ? s.particles.file.empty()
                     : scope == KeyScope::bed_file      ? !s.particles.file.empty()
                                                        : true;
    return has ? kind.write(member(s)) : Text();
  };
  key.same = [=](const Scene& a, const Scene& b) {
    if (scope == KeyScope::bar && (!a.stirrer || !b.stirrer)) return a.stirrer.has_value() == b.stirrer.has_value();
    return member(a) == member(b);
  };
  return key;
}

template <class... A>
SceneKey key(const char* t, const char* k, A... a) {
  return make_key(KeyScope::every_scene, t, k, a...);
}

//! A [stirrer] key: bar(b) is the member of the scene's StirrerSpec b.
template <class Kind, class Bar, class... A>
SceneKey bar_key(const char* k, Kind kind, Bar bar, A... a) {
  return make_key(
      KeyScope::bar, "stirrer", k, kind, [bar](auto& s) -> decltype(auto) { return bar(*s.stirrer); }, a...);
}

template <class... A>
SceneKey generator_key(const char* k, A... a) {
  return make_key(KeyScope::generated_bed, "particles", k, a...);
}

// ---- Rules more than one key uses, and those too long for the table.

auto positive() {
  return rule([](double x) { return x > 0; }, "must be > 0");
}
auto non_negative() {
  return rule([](double x) { return x >= 0; }, "must be >= 0");
}
auto non_empty_path() {
  return rule([](const std::string& p) { return !p.empty(); }, "must be a non-empty path");
}

double smallest_extent(const Scene& s) {
  double smallest = s.domain.max[0] - s.domain.min[0];
  for (int a = 1; a < 3; ++a) smallest = std::min(smallest, s.domain.max[a] - s.domain.min[a]);
  return smallest;
}

const auto max_exceeds_min = [](const std::array<double, 3>& max, const Scene& s, bool) -> Fault {
  for (int a = 0; a < 3; ++a)
    if (!(max[a] > s.domain.min[a]))
      return std::string("must exceed domain.min on every axis (axis ") + "xyz"[a] + ": " + format_double(max[a]) +
             " <= " + format_double(s.domain.min[a]) + ")";
  return std::nullopt;
};

// The bar inside the domain. A tolerance of a nanometre per metre keeps a bar exactly flush
// with a wall legal. The reach of the bar's size and stroke is judged from a corner inside the
// domain (a corner outside is start's error).
double tolerance(const Scene& s, int axis) { return 1e-9 * (s.domain.max[axis] - s.domain.min[axis]); }
std::string domain_range(const Scene& s, int axis) {
  return std::string("domain ") + "xy"[axis] + " in [" + format_double(s.domain.min[axis]) + ", " +
         format_double(s.domain.max[axis]) + "]";
}
bool corner_inside(const Scene& s) {
  const auto& c = s.stirrer->start;
  return c[0] >= s.domain.min[0] - tolerance(s, 0) && c[1] >= s.domain.min[1] - tolerance(s, 1) &&
         c[0] < s.domain.max[0] && c[1] < s.domain.max[1];
}
//! The bar reaches `reach` along `axis` (of a corner inside the domain): within the domain?
Fault bar_reach(const Scene& s, int axis, double reach, const std::string& what) {
  if (!corner_inside(s) || reach <= s.domain.max[axis] + tolerance(s, axis)) return std::nullopt;
  return what + format_double(reach) + ", outside " + domain_range(s, axis);
}
auto corner_in_domain() {
  return rule([](const auto&, const Scene& s) { return corner_inside(s); },
              [](const Scene& s) {
                return "the bar's corner must lie inside the domain (" + domain_range(s, 0) + ", " +
                       domain_range(s, 1) + ")";
              });
}
const auto size_within_domain = [](const std::array<double, 2>& size, const Scene& s, bool) -> Fault {
  const auto& c = s.stirrer->start;
  if (Fault f = bar_reach(s, 1, c[1] + size[1], "the bar reaches y = ")) return f;
  return bar_reach(s, 0, c[0] + size[0], "the bar reaches x = ");
};
const auto stroke_within_domain = [](double stroke, const Scene& s, bool) -> Fault {
  const auto& b = *s.stirrer;
  return bar_reach(s, 0, b.start[0] + b.size[0] + stroke, "at the end of the stroke the bar reaches x = ");
};

const auto exclude_stroke_ends_range = [](double x, const Scene& s, bool) -> Fault {
  if (s.stirrer && s.stirrer->stroke > 0) {
    if (x >= 0 && x < 0.25 * s.stirrer->period) return std::nullopt;
    return "must be in [0, stirrer.period / 4) = [0, " + format_double(0.25 * s.stirrer->period) +
           ") s (the half-width around each stroke end; 0: none)";
  }
  if (x == 0) return std::nullopt;
  return std::string("must be 0: the scene has no moving stirrer, so no stroke ends");
};

//! The keys [material] and [wall_material] share: `of(s)` is the table's member of the scene,
//! `absent(m)` what the absence of member m's key means.
template <class Of, class Absent>
void add_surface_keys(std::vector<SceneKey>& keys, const char* t, Of of, Absent absent) {
  const auto at = [of](double SurfaceMaterial::*m) {
    return [ of, m ](auto& s) -> auto& { return of(s).*m; };
  };
  using M = SurfaceMaterial;
  const auto poisson = rule([](double nu) { return nu > -1 && nu < 0.5; }, "must be in (-1, 0.5)");
  keys.insert(
      keys.end(),
      {
          key(t, "youngs_modulus", Number{}, at(&M::youngs_modulus), absent(&M::youngs_modulus), positive()),
          key(t, "poisson_ratio", Number{}, at(&M::poisson_ratio), absent(&M::poisson_ratio), poisson),
          key(t, "shear_modulus", Number{}, at(&M::shear_modulus), absent(&M::shear_modulus), positive()),
          key(t, "damping_normal", Number{}, at(&M::damping_normal), absent(&M::damping_normal), non_negative()),
          key(t, "damping_tangential", Number{}, at(&M::damping_tangential), absent(&M::damping_tangential),
              non_negative()),
          key(t, "friction", Number{}, at(&M::friction), absent(&M::friction), non_negative()),
      });
}

// The table reads as one key per line (clang-format would break each call before its arguments).
// Each entry: table, key, how its value is read, its member, its absence, its rules.
// clang-format off
std::vector<SceneKey> make_table() {
  const Number number;
  const Numbers<2> pair_of_numbers;
  const Numbers<3> vector;
  const std::array<bool, 6> open_top_box = {true, true, true, false, true, true};  // the paper's
  std::vector<SceneKey> k = {
      key("domain", "min", vector, [](auto& s) -> auto& { return s.domain.min; }, Required{}),
      key("domain", "max", vector, [](auto& s) -> auto& { return s.domain.max; }, Required{}, max_exceeds_min),
      key("domain", "walls", WallNames{}, [](auto& s) -> auto& { return s.domain.walls; },
          default_to([open_top_box](const Scene&) { return open_top_box; })),

      bar_key("size", pair_of_numbers, [](auto& b) -> auto& { return b.size; }, Required{},
              rule([](const std::array<double, 2>& e) { return e[0] > 0 && e[1] > 0; }, "both extents must be > 0"),
              size_within_domain),
      bar_key("start", pair_of_numbers, [](auto& b) -> auto& { return b.start; }, Required{}, corner_in_domain()),
      bar_key("stroke", number, [](auto& b) -> auto& { return b.stroke; }, Required{}, non_negative(),
              stroke_within_domain),
      bar_key("period", number, [](auto& b) -> auto& { return b.period; }, Required{}, positive()),
      bar_key("max_force", NumberOrNone{{"none", "expected a number > 0 [N] or \"none\" (the rigid drive)"}},
              [](auto& b) -> auto& { return b.max_force; }, Defaulted{},
              rule([](const std::optional<double>& f) { return !f || *f > 0; },
                   "must be > 0 and finite [N] (or \"none\": the rigid drive)")),

      // About 2.3 kB per particle at the loose insertion packing (measured: 454 MB for 200000;
      // a settled bed's longer Verlet rows need more): 1e6 particles are 2-3 GB.
      generator_key("count", Integer{}, [](auto& s) -> auto& { return s.particles.count; }, Required{},
                    rule([](std::int64_t n) { return n >= 1 && n <= 1'000'000; }, "must be in [1, 1000000]")),
      generator_key("radius_min", number, [](auto& s) -> auto& { return s.particles.radius_min; }, Required{}, positive()),
      generator_key("radius_max", number, [](auto& s) -> auto& { return s.particles.radius_max; }, Required{},
                    rule([](double r, const Scene& s) { return r >= s.particles.radius_min; },
                         [](const Scene& s) { return "must be >= particles.radius_min = " + format_double(s.particles.radius_min); }),
                    rule([](double r, const Scene& s) { return 2 * r < smallest_extent(s); },
                         [](const Scene& s) {
                           return "the largest particle's diameter must be below the domain's smallest extent " +
                                  format_double(smallest_extent(s));
                         })),
      generator_key("distribution", Choice<Distribution, 2>{{Distribution::uniform, Distribution::uniform_volume}},
                    [](auto& s) -> auto& { return s.particles.distribution; }, Defaulted{}),
      generator_key("seed", Unsigned{}, [](auto& s) -> auto& { return s.particles.seed; }, Defaulted{}),
      make_key(KeyScope::bed_file, "particles", "file", String{}, [](auto& s) -> auto& { return s.particles.file; },
               Defaulted{}, non_empty_path()),

      key("material", "density", number, [](auto& s) -> auto& { return s.material.density; }, Required{}, positive()),
  };
  add_surface_keys(k, "material", [](auto& s) -> auto& { return s.material; }, [](auto) { return Required{}; });
  add_surface_keys(k, "wall_material", [](auto& s) -> auto& { return s.wall_material; },
                   [](double SurfaceMaterial::*m) { return default_to([m](const Scene& s) { return s.material.*m; }); });
  k.insert(k.end(), {
      key("contact", "normal", Choice<NormalLaw, 2>{{NormalLaw::hooke, NormalLaw::hertz}},
          [](auto& s) -> auto& { return s.contact_normal; }, Defaulted{}),
      key("contact", "tangential_start", Choice<TangentialStart, 2>{{TangentialStart::step, TangentialStart::touch}},
          [](auto& s) -> auto& { return s.contact_tangential_start; }, Defaulted{}),

      key("integrator", "scheme", Choice<IntegratorScheme, 2>{{IntegratorScheme::gear6, IntegratorScheme::verlet}},
          [](auto& s) -> auto& { return s.integrator.scheme; }, Defaulted{}),
      key("integrator", "skin", number, [](auto& s) -> auto& { return s.integrator.skin; }, Defaulted{},
          rule([](double skin, const Scene& s) { return skin >= 0 && skin < smallest_extent(s); },
               [](const Scene& s) {
                 return "must be in [0, " + format_double(smallest_extent(s)) + ") (the domain's smallest extent)";
               })),

      key("time", "dt", NumberOrWord{"auto", "expected a number > 0 [s] or \"auto\""},
          [](auto& s) { return std::tie(s.time.dt_auto, s.time.dt); }, Defaulted{},
          rule([](const auto& dt) { return std::get<0>(dt) || std::get<1>(dt) > 0; }, "must be > 0 (or \"auto\")")),
      key("time", "dt_safety", number, [](auto& s) -> auto& { return s.time.dt_safety; }, Defaulted{},
          rule([](double f) { return f > 0 && f <= 1; }, "must be in (0, 1]")),
      key("time", "dt_check", Choice<DtCheck, 3>{{DtCheck::refuse, DtCheck::warn, DtCheck::off}},
          [](auto& s) -> auto& { return s.time.dt_check; }, Defaulted{}),
      key("time", "duration", number, [](auto& s) -> auto& { return s.time.duration; }, Defaulted{},
          rule([](double d) { return d >= 0; }, "must be >= 0 (0: only settle the bed)")),
      key("time", "settle", number, [](auto& s) -> auto& { return s.time.settle; }, Defaulted{}, non_negative()),
      key("time", "resettle", number, [](auto& s) -> auto& { return s.time.resettle; }, Defaulted{},
          rule([](double d) { return d >= 0; }, "must be >= 0 (0: never re-settle)")),

      key("physics", "gravity", vector, [](auto& s) -> auto& { return s.gravity; }, Defaulted{}),
  });
  // One sample per step at most.
  const auto not_below_dt = rule([](double interval, const Scene& s) { return s.time.dt_auto || interval >= s.time.dt; },
                                 [](const Scene& s) {
                                   return "must be >= time.dt = " + format_double(s.time.dt) +
                                          " (one sample per step at most)";
                                 });
  k.insert(k.end(), {
      key("output", "file", String{}, [](auto& s) -> auto& { return s.output.file; }, Defaulted{}, non_empty_path()),
      key("output", "snapshot_interval", number, [](auto& s) -> auto& { return s.output.snapshot_interval; },
          Defaulted{}, positive(), not_below_dt),
      key("output", "timeseries_interval", number, [](auto& s) -> auto& { return s.output.timeseries_interval; },
          Defaulted{}, positive(), not_below_dt),
      key("output", "checkpoint_interval", number, [](auto& s) -> auto& { return s.output.checkpoint_interval; },
          Defaulted{}, positive(), not_below_dt),

      key("analysis", "rv", number, [](auto& s) -> auto& { return s.analysis.rv; }, Defaulted{}, positive()),
      // A settle-only scene (duration 0) has no stirring to analyse: its default window is empty.
      key("analysis", "window", pair_of_numbers, [](auto& s) -> auto& { return s.analysis.window; },
          default_to([](const Scene& s) { return std::array<double, 2>{0.0, s.time.duration}; }),
          rule([](const std::array<double, 2>& w) { return w[0] >= 0; }, "t1 must be >= 0"),
          rule([](const std::array<double, 2>& w, const Scene& s, bool given) {
                 return !(s.time.duration > 0 || given) || w[1] > w[0];
               }, "must satisfy t1 < t2")),
      key("analysis", "exclude_stroke_ends", number, [](auto& s) -> auto& { return s.analysis.exclude_stroke_ends; },
          Defaulted{}, exclude_stroke_ends_range),
      key("analysis", "pi_mean_window", pair_of_numbers, [](auto& s) -> auto& { return s.analysis.pi_mean_window; },
          default_to([](const Scene& s) { return s.analysis.window; }),
          rule([](const std::array<double, 2>& w) { return w[0] >= 0; }, "t1 must be >= 0"),
          rule([](const std::array<double, 2>& w, const Scene& s, bool given) {
                 return !(s.time.duration > 0 || given) || w[1] > w[0];
               }, "must satisfy t1 < t2")),
      key("analysis", "mixing_classes", Choice<MixingClasses, 2>{{MixingClasses::median, MixingClasses::y_classes}},
          [](auto& s) -> auto& { return s.analysis.mixing_classes; }, Defaulted{}),
      key("analysis", "lacey", Boolean{}, [](auto& s) -> auto& { return s.analysis.lacey; }, Defaulted{}),
      // Below half a diameter a cell holds at most a few centres; above 100 diameters one cell is the bed.
      key("analysis", "lacey_cell", number, [](auto& s) -> auto& { return s.analysis.lacey_cell; }, Defaulted{},
          rule([](double c) { return c >= kMinLaceyCell && c <= kMaxLaceyCell; },
               "must be in [" + format_double(kMinLaceyCell) + ", " + format_double(kMaxLaceyCell) +
                   "] largest particle diameters (2 particles.radius_max)")),
      key("analysis", "lacey_fraction", Choice<LaceyBasis, 2>{{LaceyBasis::volume, LaceyBasis::count}},
          [](auto& s) -> auto& { return s.analysis.lacey_fraction; }, Defaulted{}),
      key("analysis", "lacey_min_count", Integer{}, [](auto& s) -> auto& { return s.analysis.lacey_min_count; },
          Defaulted{},
          rule([](std::int64_t n) { return n >= 1 && n <= kMaxLaceyMinCount; },
               "must be an integer in [1, " + std::to_string(kMaxLaceyMinCount) + "] (particles per sample cell)")),
      key("analysis", "nearest_neighbour", Boolean{}, [](auto& s) -> auto& { return s.analysis.nearest_neighbour; },
          Defaulted{}),
      key("analysis", "neighbours", Integer{}, [](auto& s) -> auto& { return s.analysis.neighbours; }, Defaulted{},
          rule([](std::int64_t k) { return k >= 1 && k <= kMaxNeighbours; },
               "must be an integer in [1, " + std::to_string(kMaxNeighbours) + "] (nearest neighbours per particle)")),
      key("analysis", "doucet", Boolean{}, [](auto& s) -> auto& { return s.analysis.doucet; }, Defaulted{}),

      // Up to 2: below it the contact point (the middle of the overlap) stays inside both
      // spheres for every pair of radii (equal radii reach the bound first), so the contact
      // geometry holds.
      key("guard", "max_overlap", number, [](auto& s) -> auto& { return s.guard.max_overlap; }, Defaulted{},
          rule([](double f) { return f > 0 && f <= 2; }, "must be in (0, 2] (a fraction of the reduced radius)")),
      key("guard", "max_speed", NumberOrWord{"auto", "expected a number >= 0 [m/s] (0 = off) or \"auto\""},
          [](auto& s) { return std::tie(s.guard.max_speed_auto, s.guard.max_speed); }, Defaulted{},
          rule([](const auto& v) { return std::get<0>(v) || std::get<1>(v) >= 0; },
               "must be >= 0 [m/s] (0 = off) or \"auto\"")),
      key("guard", "energy_jump", number, [](auto& s) -> auto& { return s.guard.energy_jump; }, Defaulted{},
          rule([](double j) { return j == 0 || j > 1; }, "must be 0 (off) or > 1")),

      key("ensemble", "velocity_perturbation", number,
          [](auto& s) -> auto& { return s.ensemble.velocity_perturbation; }, Defaulted{},
          rule([](double p) { return p >= 0 && p <= kMaxVelocityPerturbation; },
               "must be in [0, " + format_double(kMaxVelocityPerturbation) + "] m/s (a perturbation, 0 = none)")),
      key("ensemble", "member", Unsigned{}, [](auto& s) -> auto& { return s.ensemble.member; }, Defaulted{}),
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
