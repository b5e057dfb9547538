// The energy-jump rule of the guard (see energy_jump.hpp).
#include "driver/energy_jump.hpp"

#include <scene/bed.hpp>

#include <cmath>
#include <sstream>

namespace granmix {

EnergyJumpRule make_energy_jump_rule(const Scene& scene, double bed_mass, double rmax) {
  const double g = gravity_norm(scene.gravity);
  EnergyJumpRule r;
  r.energy_jump = scene.guard.energy_jump;
  r.floor = g > 0 ? bed_mass * g * rmax : 0.5 * bed_mass * 1.0 * 1.0;
  return r;
}

EngineError energy_jump_error(const EnergyJumpRule& rule, const HostParticles& host, double before, double now,
                              std::int64_t step, double t, double dt) {
  GlobalId fastest = -1;
  double fastest_v2 = -1;
  for (int i = 0; i < host.size(); ++i) {
    const double v2 = host.v(i, 0) * host.v(i, 0) + host.v(i, 1) * host.v(i, 1) + host.v(i, 2) * host.v(i, 2);
    if (v2 > fastest_v2 || (v2 == fastest_v2 && host.gid(i) < fastest)) {
      fastest_v2 = v2;
      fastest = host.gid(i);
    }
  }
  std::ostringstream m;
  m << "stability guard tripped at step " << step << " (t = " << t << " s, dt = " << dt
    << " s): the bed's kinetic energy jumped from " << before << " J to " << now << " J within one row (limit "
    << rule.energy_jump << " x max(previous, floor " << rule.floor << " J)); fastest particle id " << fastest << " at "
    << std::sqrt(fastest_v2) << " m/s; suggested dt <= " << 0.5 * dt << " s";
  EngineError err(m.str(), kErrorEnergyJump);
  err.step = step;
  err.time = t;
  err.dt = dt;
  err.suggested_dt = 0.5 * dt;
  return err;
}

}  // namespace granmix
