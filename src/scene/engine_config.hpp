#pragma once
//! From a scene and its bed to the engine's EngineConfig.
#include "bed.hpp"

#include <granmix/engine_config.hpp>

#include <string>

namespace granmix {

//! Shortest collision time of the bed under the scene's law (contact_time.hpp): the smallest
//! particles against each other (r_eff = rmin/2, m_eff = m_min/2, particle material) and, when
//! the scene has a wall or a bar, against one (r_eff = rmin, m_eff = m_min, wall material).
//! Hertz uses the characteristic approach speed characteristic_speed().
double shortest_contact_time(const Scene& scene, const BedExtent& bed);
//! Hertz impact speed: max(1 m/s, sqrt(2 |g| bed.height), 2 bed.vmax, bar speed 2 stroke / period).
double characteristic_speed(const Scene& scene, const BedExtent& bed);
//! time.dt, or dt_safety * shortest_contact_time for dt = "auto".
double resolve_dt(const Scene& scene, const BedExtent& bed);

//! guard.max_speed = "auto" is this multiple of characteristic_speed() (see apps/scenes/README.md,
//! [guard]): no force in a scene accelerates a particle past the characteristic speed (contacts
//! only return or dissipate energy), a light particle struck by a heavy one leaves at up to
//! twice the striker's speed, and a factor 5 above that keeps legitimate splashes clear of it.
constexpr double kMaxSpeedFactor = 10.0;
//! The resolved guard.max_speed [m/s] (0 = off).
double guard_speed_limit(const Scene& scene, const BedExtent& bed);

//! The time-step check at the start of a run (time.dt_check; apps/scenes/README.md, "Time-step
//! check"): dt against t_lim = min(t_c, t_R) of the smallest particle, t_c the shortest contact
//! time (shortest_contact_time) and t_R its Rayleigh time (contact_time::rayleigh, particle
//! material). Above kDtWarnFraction t_lim a warning, above kDtRefuseFraction t_lim a refusal.
//! Why these: for a linear spring the Gear-6 corrector (c0 = 3/20), undamped, amplifies the
//! amplitude per contact (t_c = pi / omega) by 6e-5 at dt = 0.1 t_c, 0.6 % at 0.2 t_c, 5 % at
//! 0.27 t_c, 21 % at 0.28 t_c and 2x at 0.32 t_c (spectral radius of the step matrix,
//! computed): the stability limit is dt ~ 0.28 t_c. At 0.2 t_c the growth is below the loss
//! the paper's damping gives per contact (gamma_n t_c / 2 = 1.5 %) and 1.4 below the limit
//! (a Hertz contact faster than the characteristic speed is shorter, t_c ~ v^(-1/5)); at
//! 0.1 t_c it is negligible. The paper's dt = 1e-5 s is 0.038 t_lim (t_R = 2.64e-4 s), dt =
//! "auto" with the default dt_safety (t_c/15) 0.074 t_lim: both pass silently.
constexpr double kDtWarnFraction = 0.1;
constexpr double kDtRefuseFraction = 0.2;
struct TimeStepCheck {
  enum Verdict { ok, warn, refuse };
  double dt = 0, contact_time = 0, rayleigh_time = 0, limit_time = 0;  //!< [s]; limit_time = min(t_c, t_R)
  Verdict verdict = ok;
  std::string key;      //!< the key a user changes: "time.dt", or "time.dt_safety" for dt = "auto"
  std::string message;  //!< for warn and refuse: dt, the two times, the limit, how to override
};
//! Evaluates dt for the scene and bed; the verdict ignores time.dt_check (the caller applies it).
TimeStepCheck check_time_step(const Scene& scene, const BedExtent& bed, double dt);

//! Contact parameters, law, gravity, planes (slot k = 2 axis + (0 "-", 1 "+") at the domain's
//! min/max), bar (full domain z span, at rest at its start), binning grid (the domain box
//! stretched along "up" to bed.height), dt and the guard's limits ([guard]). Throws std::invalid_argument for an empty
//! bed.
EngineConfig make_engine_config(const Scene& scene, const BedExtent& bed);
inline EngineConfig make_engine_config(const Scene& scene, const PreparedBed& bed) {
  return make_engine_config(scene, bed.extent);
}

}  // namespace granmix
