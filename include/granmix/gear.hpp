#pragma once
//! Gear predictor-corrector coefficients (C. W. Gear, "Numerical Initial Value Problems in
//! Ordinary Differential Equations", Prentice-Hall 1971; tabulated in M. P. Allen and
//! D. J. Tildesley, "Computer Simulation of Liquids", Oxford 1987, section 3.2 and appendix E).
//!
//! State is kept as unscaled time derivatives; the corrector below applies the coefficients
//! of the scaled (Nordsieck) form r_k = dt^k / k! d^k r / dt^k.
#include <granmix/types.hpp>

namespace granmix {

//! Six-value set for a second-order equation (positions). c0 = 3/16 is Gear's value for
//! forces that depend on position only; Allen & Tildesley recommend 3/20 when forces depend
//! on velocity, as DEM damping and friction do.
struct GearSecondOrder6 {
  real c[6];
  static GearSecondOrder6 position_forces() {
    return {{3.0 / 16.0, 251.0 / 360.0, 1.0, 11.0 / 18.0, 1.0 / 6.0, 1.0 / 60.0}};
  }
  static GearSecondOrder6 velocity_forces() {
    return {{3.0 / 20.0, 251.0 / 360.0, 1.0, 11.0 / 18.0, 1.0 / 6.0, 1.0 / 60.0}};
  }
};

//! Six-value set for a first-order equation (angular velocity: dw/dt = T / I).
struct GearFirstOrder6 {
  real c[6];
  static GearFirstOrder6 standard() { return {{95.0 / 288.0, 1.0, 25.0 / 24.0, 35.0 / 72.0, 5.0 / 48.0, 1.0 / 120.0}}; }
};

//! Step-size dependent factors, computed once per dt.
struct GearFactors {
  real dt = 0;
  // Predictor: Taylor coefficients dt^k / k!.
  real t1 = 0, t2 = 0, t3 = 0, t4 = 0, t5 = 0;
  // Translation corrector: x^(k) += gx[k] * (a_new - a_pred).
  real gx[6] = {0, 0, 0, 0, 0, 0};
  // Rotation corrector: w^(k) += gw[k] * (dw_new - dw_pred).
  real gw[6] = {0, 0, 0, 0, 0, 0};

  static GearFactors make(real dt, const GearSecondOrder6& second, const GearFirstOrder6& first) {
    GearFactors f;
    f.dt = dt;
    f.t1 = dt;
    f.t2 = dt * dt / 2;
    f.t3 = dt * dt * dt / 6;
    f.t4 = dt * dt * dt * dt / 24;
    f.t5 = dt * dt * dt * dt * dt / 120;
    // Scaled correction of the second derivative is (dt^2/2) * delta_a; unscale with k!/dt^k.
    const real fact[6] = {1, 1, 2, 6, 24, 120};
    const real s2 = dt * dt / 2;
    const real s1 = dt;
    real dtk = 1;
    for (int k = 0; k < 6; ++k) {
      f.gx[k] = second.c[k] * s2 * fact[k] / dtk;
      f.gw[k] = first.c[k] * s1 * fact[k] / dtk;
      dtk *= dt;
    }
    return f;
  }
};

}  // namespace granmix
