// The scene writer (to_toml), equality and the built-in paper scene.
#include "scene.hpp"
#include "toml_text.hpp"

#include "paper_scene_text.hpp"  // generated from apps/scenes/paper.toml

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <tuple>

namespace granmix {

namespace scene_detail {

std::string format_double(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  // Shortest round-trip form: reads back bit for bit.
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
          char esc[8];
          std::snprintf(esc, sizeof esc, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
          out += esc;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string show(const toml::node& n) {
  if (const auto* v = n.as_string()) return quote(v->get());
  if (const auto* v = n.as_integer()) return std::to_string(v->get());
  if (const auto* v = n.as_floating_point()) return format_double(v->get());
  if (const auto* v = n.as_boolean()) return v->get() ? "true" : "false";
  if (const auto* a = n.as_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < a->size(); ++i) out += (i ? ", " : "") + show((*a)[i]);
    return out + "]";
  }
  if (n.is_table()) return "(a table)";
  return "(a date/time)";
}

}  // namespace scene_detail

using scene_detail::format_double;
using scene_detail::quote;

const char* to_string(NormalLaw law) { return law == NormalLaw::hooke ? "hooke" : "hertz"; }
const char* to_string(Distribution d) { return d == Distribution::uniform ? "uniform" : "uniform_volume"; }
const char* to_string(IntegratorScheme s) { return s == IntegratorScheme::verlet ? "verlet" : "gear6"; }
const char* to_string(TangentialStart t) { return t == TangentialStart::touch ? "touch" : "step"; }
const char* to_string(DtCheck c) { return c == DtCheck::refuse ? "refuse" : c == DtCheck::warn ? "warn" : "off"; }

namespace {

template <std::size_t N>
std::string list(const std::array<double, N>& a) {
  std::string out = "[";
  for (std::size_t i = 0; i < N; ++i) out += (i ? ", " : "") + format_double(a[i]);
  return out + "]";
}

void surface_keys(std::ostringstream& os, const SurfaceMaterial& m) {
  os << "youngs_modulus = " << format_double(m.youngs_modulus) << "\n"
     << "poisson_ratio = " << format_double(m.poisson_ratio) << "\n"
     << "shear_modulus = " << format_double(m.shear_modulus) << "\n"
     << "damping_normal = " << format_double(m.damping_normal) << "\n"
     << "damping_tangential = " << format_double(m.damping_tangential) << "\n"
     << "friction = " << format_double(m.friction) << "\n";
}

auto surface_tie(const SurfaceMaterial& m) {
  return std::tie(m.youngs_modulus, m.poisson_ratio, m.shear_modulus, m.damping_normal, m.damping_tangential,
                  m.friction);
}

bool same(const std::optional<StirrerSpec>& a, const std::optional<StirrerSpec>& b) {
  if (a.has_value() != b.has_value()) return false;
  if (!a) return true;
  return std::tie(a->size, a->start, a->stroke, a->period, a->max_force) ==
         std::tie(b->size, b->start, b->stroke, b->period, b->max_force);
}

}  // namespace

std::string to_toml(const Scene& s) {
  std::ostringstream os;
  os << "# granmix scene, resolved (every default filled in)\n\n[domain]\n"
     << "min = " << list(s.domain.min) << "\nmax = " << list(s.domain.max) << "\nwalls = [";
  bool first = true;
  for (int k = 0; k < 6; ++k) {
    if (!s.domain.walls[k]) continue;
    os << (first ? "" : ", ") << quote(kWallNames[k]);
    first = false;
  }
  os << "]\n";
  if (s.stirrer) {
    os << "\n[stirrer]\nsize = " << list(s.stirrer->size) << "\nstart = " << list(s.stirrer->start)
       << "\nstroke = " << format_double(s.stirrer->stroke) << "\nperiod = " << format_double(s.stirrer->period)
       << "\nmax_force = " << (s.stirrer->max_force ? format_double(*s.stirrer->max_force) : std::string("\"none\""))
       << "\n";
  }
  os << "\n[particles]\n";
  if (!s.particles.file.empty()) {
    os << "file = " << quote(s.particles.file) << "\n";
  } else {
    os << "count = " << s.particles.count << "\nradius_min = " << format_double(s.particles.radius_min)
       << "\nradius_max = " << format_double(s.particles.radius_max) << "\ndistribution = \""
       << to_string(s.particles.distribution) << "\"\nseed = " << s.particles.seed << "\n";
  }
  os << "\n[material]\ndensity = " << format_double(s.material.density) << "\n";
  surface_keys(os, s.material);
  os << "\n[wall_material]\n";
  surface_keys(os, s.wall_material);
  os << "\n[contact]\nnormal = \"" << to_string(s.contact_normal) << "\"\ntangential_start = \""
     << to_string(s.contact_tangential_start) << "\"\n"
     << "\n[integrator]\nscheme = \"" << to_string(s.integrator.scheme) << "\"\nskin = "
     << format_double(s.integrator.skin) << "\n"
     << "\n[time]\ndt = " << (s.time.dt_auto ? std::string("\"auto\"") : format_double(s.time.dt))
     << "\ndt_safety = " << format_double(s.time.dt_safety) << "\ndt_check = \"" << to_string(s.time.dt_check)
     << "\"\nduration = " << format_double(s.time.duration)
     << "\nsettle = " << format_double(s.time.settle) << "\nresettle = " << format_double(s.time.resettle) << "\n"
     << "\n[physics]\ngravity = " << list(s.gravity) << "\n"
     << "\n[output]\nfile = " << quote(s.output.file)
     << "\nsnapshot_interval = " << format_double(s.output.snapshot_interval)
     << "\ntimeseries_interval = " << format_double(s.output.timeseries_interval)
     << "\ncheckpoint_interval = " << format_double(s.output.checkpoint_interval) << "\n"
     << "\n[analysis]\nrv = " << format_double(s.analysis.rv) << "\nwindow = " << list(s.analysis.window)
     << "\nexclude_stroke_ends = " << format_double(s.analysis.exclude_stroke_ends) << "\n"
     << "\n[guard]\nmax_overlap = " << format_double(s.guard.max_overlap)
     << "\nmax_speed = " << (s.guard.max_speed_auto ? std::string("\"auto\"") : format_double(s.guard.max_speed))
     << "\nenergy_jump = " << format_double(s.guard.energy_jump) << "\n"
     << "\n[ensemble]\nvelocity_perturbation = " << format_double(s.ensemble.velocity_perturbation)
     << "\nmember = " << s.ensemble.member << "\n";
  return os.str();
}

bool operator==(const Scene& a, const Scene& b) {
  const auto& pa = a.particles;
  const auto& pb = b.particles;
  return a.domain.min == b.domain.min && a.domain.max == b.domain.max && a.domain.walls == b.domain.walls &&
         same(a.stirrer, b.stirrer) &&
         std::tie(pa.count, pa.radius_min, pa.radius_max, pa.distribution, pa.seed, pa.file) ==
             std::tie(pb.count, pb.radius_min, pb.radius_max, pb.distribution, pb.seed, pb.file) &&
         a.material.density == b.material.density && surface_tie(a.material) == surface_tie(b.material) &&
         surface_tie(a.wall_material) == surface_tie(b.wall_material) && a.contact_normal == b.contact_normal &&
         a.contact_tangential_start == b.contact_tangential_start &&
         a.integrator.scheme == b.integrator.scheme && a.integrator.skin == b.integrator.skin &&
         std::tie(a.time.dt_auto, a.time.dt, a.time.dt_safety, a.time.dt_check, a.time.duration, a.time.settle,
                  a.time.resettle) == std::tie(b.time.dt_auto, b.time.dt, b.time.dt_safety, b.time.dt_check,
                                                b.time.duration, b.time.settle, b.time.resettle) &&
         std::tie(a.guard.max_overlap, a.guard.max_speed_auto, a.guard.max_speed, a.guard.energy_jump) ==
             std::tie(b.guard.max_overlap, b.guard.max_speed_auto, b.guard.max_speed, b.guard.energy_jump) &&
         a.gravity == b.gravity && a.output.file == b.output.file &&
         a.output.snapshot_interval == b.output.snapshot_interval &&
         a.output.timeseries_interval == b.output.timeseries_interval &&
         a.output.checkpoint_interval == b.output.checkpoint_interval && a.analysis.rv == b.analysis.rv &&
         a.analysis.window == b.analysis.window && a.analysis.exclude_stroke_ends == b.analysis.exclude_stroke_ends &&
         a.ensemble.velocity_perturbation == b.ensemble.velocity_perturbation &&
         a.ensemble.member == b.ensemble.member;
}

std::string_view paper_scene_text() { return {scene_detail::kPaperSceneText, sizeof(scene_detail::kPaperSceneText) - 1}; }

Scene default_scene(const std::vector<std::string>& overrides) {
  return parse_scene(std::string(paper_scene_text()), overrides, "<built-in paper scene>");
}

}  // namespace granmix
