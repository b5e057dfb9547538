#pragma once
//! The guard's host-side rule (README.md, "Stability guard and exit codes"): at every
//! /timeseries row, the bed's kinetic energy (translational + rotational) E_k trips the guard
//! (kErrorEnergyJump) when
//!   E_k > energy_jump * max(E_k at the previous row, floor),
//! floor = M |g| r_max (the potential energy of lifting the whole bed by one largest radius,
//! i.e. an rms speed of sqrt(2 |g| r_max), 0.55 m/s for the paper's particles: far above any
//! stirred-bed motion, so waking from rest never trips), or 0.5 M (1 m/s)^2 without gravity
//! (the characteristic speed's lower bound). energy_jump = guard.energy_jump; 0 = off.
#include <granmix/guard.hpp>
#include <granmix/particles.hpp>

#include <scene/scene.hpp>

#include <algorithm>
#include <cstdint>

namespace granmix {

struct EnergyJumpRule {
  double energy_jump = 0;
  double floor = 0;  //!< [J]
  //! True when `now` is a jump over `before`.
  bool tripped(double before, double now) const {
    return energy_jump > 0 && !(now <= energy_jump * std::max(before, floor));
  }
};

//! The rule of a scene for a bed of mass bed_mass [kg] and largest radius rmax [m].
EnergyJumpRule make_energy_jump_rule(const Scene& scene, double bed_mass, double rmax);

//! The guard's error for a jump from `before` to `now` [J] at (step, t) with dt: the fastest
//! particle of host named, half of dt suggested.
EngineError energy_jump_error(const EnergyJumpRule& rule, const HostParticles& host, double before, double now,
                              std::int64_t step, double t, double dt);

}  // namespace granmix
