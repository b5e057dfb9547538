#pragma once
//! Duration of one binary collision under the engine's contact laws (contact_law.hpp), as
//! pure functions: dt = "auto" is a fraction of the shortest of these. The derivations are
//! in apps/scenes/README.md ("time.dt = auto").
#include <cmath>

namespace granmix::contact_time {

constexpr double kPi = 3.14159265358979323846;

inline double sphere_mass(double density, double r) { return density * (4.0 / 3.0) * kPi * r * r * r; }

//! Hooke spring-dashpot, m_eff h'' = -kn r_eff h - m_eff gamma_n h':
//! a damped oscillator with w0^2 = kn r_eff / m_eff and decay rate gamma_n / 2; contact
//! lasts half a damped period, t_c = pi / sqrt(w0^2 - (gamma_n/2)^2). An over-damped
//! contact (no rebound) falls back to the undamped pi / w0, which is always shorter.
inline double hooke(double kn, double r_eff, double m_eff, double gamma_n) {
  const double w0_sq = kn * r_eff / m_eff;
  const double w_sq = w0_sq - 0.25 * gamma_n * gamma_n;
  return kPi / std::sqrt(w_sq > 0 ? w_sq : w0_sq);
}

//! Coefficient of the Hertz time t_c = c (m_eff^2 / (K^2 v))^(1/5) for m h'' = -K h^(3/2):
//! c = 2 (5/4)^(2/5) * integral_0^1 du / sqrt(1 - u^(5/2)), the integral being
//! sqrt(pi) Gamma(7/5) / Gamma(9/10) = 1.4716...; c = 3.2181...
inline double hertz_coefficient() {
  return 2.0 * std::pow(1.25, 0.4) * std::sqrt(kPi) * std::tgamma(1.4) / std::tgamma(0.9);
}

//! Undamped Hertz contact for the engine's law F = kn sqrt(r_eff) h^(3/2), i.e. K = kn sqrt(r_eff),
//! at approach speed v: t_c = c (m_eff^2 / (kn^2 r_eff v))^(1/5). With the classical
//! F = (4/3) E* sqrt(R*) h^(3/2) (E* = 3 kn / 4) this is the textbook 2.868 (m*^2 / (R* E*^2 v))^(1/5).
inline double hertz(double kn, double r_eff, double m_eff, double v) {
  return hertz_coefficient() * std::pow(m_eff * m_eff / (kn * kn * r_eff * v), 0.2);
}

//! Rayleigh time of a sphere of radius r: the time a Rayleigh surface wave takes to cross it,
//! t_R = pi r sqrt(rho / G) / (0.1631 nu + 0.8766) (the fit of the Rayleigh wave speed
//! v_R / v_shear = 0.1631 nu + 0.8766, as commonly used for DEM time steps). The usual DEM bound for the tangential
//! (shear-modulus) stiffness, which the contact time of the normal law does not see.
inline double rayleigh(double r, double density, double shear_modulus, double poisson_ratio) {
  return kPi * r * std::sqrt(density / shear_modulus) / (0.1631 * poisson_ratio + 0.8766);
}

}  // namespace granmix::contact_time
