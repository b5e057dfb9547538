// Scene + bed -> EngineConfig, including dt = "auto".
#include "engine_config.hpp"

#include "contact_time.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace granmix {

namespace {

ContactParams params(const SurfaceMaterial& m) {
  return ContactParams::from_material(m.youngs_modulus, m.poisson_ratio, m.shear_modulus, m.damping_normal,
                                      m.damping_tangential, m.friction);
}

std::string format(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", x);
  return buf;
}

void require_bed(const BedExtent& bed) {
  if (!(bed.rmin > 0) || !(bed.rmax >= bed.rmin))
    throw std::invalid_argument("granmix::make_engine_config: the bed extent has no valid radii");
}

}  // namespace

double characteristic_speed(const Scene& s, const BedExtent& bed) {
  const double g = std::sqrt(s.gravity[0] * s.gravity[0] + s.gravity[1] * s.gravity[1] + s.gravity[2] * s.gravity[2]);
  double v = std::max(1.0, std::sqrt(2 * g * bed.height));
  v = std::max(v, 2 * bed.vmax);  // two particles flying at each other
  if (s.stirrer) v = std::max(v, 2 * s.stirrer->stroke / s.stirrer->period);
  return v;
}

double shortest_contact_time(const Scene& s, const BedExtent& bed) {
  require_bed(bed);
  const double m = contact_time::sphere_mass(s.material.density, bed.rmin);
  const double v = characteristic_speed(s, bed);
  auto time = [&](const ContactParams& p, double r_eff, double m_eff) {
    return s.contact_normal == NormalLaw::hooke ? contact_time::hooke(p.kn, r_eff, m_eff, p.gamma_n)
                                                : contact_time::hertz(p.kn, r_eff, m_eff, v);
  };
  double t = time(params(s.material), 0.5 * bed.rmin, 0.5 * m);
  const bool any_wall = s.stirrer.has_value() || std::count(s.domain.walls.begin(), s.domain.walls.end(), true) > 0;
  if (any_wall) t = std::min(t, time(params(s.wall_material), bed.rmin, m));
  return t;
}

double resolve_dt(const Scene& s, const BedExtent& bed) {
  return s.time.dt_auto ? s.time.dt_safety * shortest_contact_time(s, bed) : s.time.dt;
}

TimeStepCheck check_time_step(const Scene& s, const BedExtent& bed, double dt) {
  require_bed(bed);
  TimeStepCheck c;
  c.dt = dt;
  c.contact_time = shortest_contact_time(s, bed);
  c.rayleigh_time =
      contact_time::rayleigh(bed.rmin, s.material.density, s.material.shear_modulus, s.material.poisson_ratio);
  c.limit_time = std::min(c.contact_time, c.rayleigh_time);
  c.key = s.time.dt_auto ? "time.dt_safety" : "time.dt";
  const double ratio = dt / c.limit_time;
  // NaN (an absurd material) counts as too large.
  c.verdict = ratio <= kDtWarnFraction     ? TimeStepCheck::ok
              : ratio <= kDtRefuseFraction ? TimeStepCheck::warn
                                           : TimeStepCheck::refuse;
  if (c.verdict == TimeStepCheck::ok) return c;
  std::ostringstream m;
  m << (s.time.dt_auto ? "time.dt_safety = " + format(s.time.dt_safety) + " gives dt = " : "time.dt = ") << format(dt)
    << " s, " << format(ratio) << " x min(t_c, t_R) of the smallest particle (r = " << format(bed.rmin)
    << " m: " << to_string(s.contact_normal) << " contact time t_c = " << format(c.contact_time)
    << " s, Rayleigh time t_R = " << format(c.rayleigh_time) << " s); "
    << (c.verdict == TimeStepCheck::refuse ? "allowed" : "recommended")
    << ": dt <= " << format((c.verdict == TimeStepCheck::refuse ? kDtRefuseFraction : kDtWarnFraction) * c.limit_time)
    << " s (" << (c.verdict == TimeStepCheck::refuse ? kDtRefuseFraction : kDtWarnFraction)
    << " x min(t_c, t_R); the Gear-6 integrator is unstable above about 0.28 t_c)";
  if (c.verdict == TimeStepCheck::refuse) m << "; to run it anyway set time.dt_check = \"warn\" or \"off\"";
  c.message = m.str();
  return c;
}

double guard_speed_limit(const Scene& s, const BedExtent& bed) {
  return s.guard.max_speed_auto ? kMaxSpeedFactor * characteristic_speed(s, bed) : s.guard.max_speed;
}

EngineConfig make_engine_config(const Scene& s, const BedExtent& bed) {
  require_bed(bed);
  EngineConfig c;
  c.dt = resolve_dt(s, bed);
  c.gravity = {s.gravity[0], s.gravity[1], s.gravity[2]};
  c.particle = params(s.material);
  c.wall = params(s.wall_material);
  c.law = s.contact_normal;
  c.particle.tangential_from_touch = c.wall.tangential_from_touch =
      s.contact_tangential_start == TangentialStart::touch;
  for (int k = 0; k < 6; ++k) {
    c.planes.position[k] = k % 2 == 0 ? s.domain.min[k / 2] : s.domain.max[k / 2];
    c.planes.active[k] = s.domain.walls[k];
  }
  c.has_bar = s.stirrer.has_value();
  if (s.stirrer) {
    c.bar.size = {s.stirrer->size[0], s.stirrer->size[1], s.domain.max[2] - s.domain.min[2]};
    c.bar.origin = {s.stirrer->start[0], s.stirrer->start[1], s.domain.min[2]};
    c.bar.stroke = s.stirrer->stroke;
    c.bar.period = s.stirrer->period;
    c.bar_max_force = s.stirrer->max_force;
  }
  std::array<double, 3> lo = s.domain.min, hi = s.domain.max;
  const UpAxis up = up_axis(s.gravity);
  if (up.sign > 0)
    hi[up.axis] = std::max(hi[up.axis], lo[up.axis] + bed.height);
  else
    lo[up.axis] = std::min(lo[up.axis], hi[up.axis] - bed.height);
  c.grid_lo = {lo[0], lo[1], lo[2]};
  c.grid_hi = {hi[0], hi[1], hi[2]};
  c.scheme = s.integrator.scheme == IntegratorScheme::verlet ? TimeScheme::verlet : TimeScheme::gear6;
  c.skin = s.integrator.skin;
  c.guard_overlap = s.guard.max_overlap;
  c.guard_speed = guard_speed_limit(s, bed);
  return c;
}

}  // namespace granmix
