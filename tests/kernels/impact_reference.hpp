#pragma once
// An independent reference for one sphere hitting a plane wall obliquely: the contact model of
// README.md "Physics" (Hooke normal spring-dashpot, tangential spring-dashpot on the integrated
// tangential displacement, capped at mu |F_n|) written out again for this one geometry, with
// none of the engine's code, and integrated as a small ODE system with classical RK4.
//
// Geometry, as the engine sees a floor: the wall normal n = +y points toward the sphere, the
// motion is in the x-y plane and the spin about z. The contact point sits at the lever
// -(r - h/2) n from the centre, so it moves along x at v_x + omega_z (r - h/2), and a
// tangential force F_t along x gives the torque lever x F_t = (r - h/2) F_t about z. The normal
// never turns, so the engine's step that keeps the history in the tangent plane does nothing
// here and the history is one number.
//
// The continuous limit of the engine's history update: each step the engine advances the
// displacement by dt * v_t, evaluates the trial force from it, and, when the trial force exceeds
// the cap and the spring alone does too, shrinks the displacement onto the spring's cap. As dt
// goes to 0 this is d(delta)/dt = v_t with that conditional shrink acting as a constraint; here
// delta is an ODE state integrated with the rest and the same conditional shrink is applied after
// every (much finer) RK4 step. The engine's update is first order in dt, the reference's error
// vanishes with its own step, so the two agree in the limit and differ at the engine's dt by
// O(dt / t_c).
#include <algorithm>
#include <cmath>

namespace granmix::test::reference {

//! One sphere against a wall of the same material, wall contact: reduced radius and mass are
//! the sphere's own.
struct SphereOnWall {
  double radius = 0, mass = 0, inertia = 0;
  double kn = 0, kt = 0;            // stiffness coefficients [Pa]
  double gamma_n = 0, gamma_t = 0;  // dissipation [1/s]
  double mu = 0;                    // Coulomb friction coefficient

  //! A solid sphere of the given density; stiffness coefficients from the paper's formulas
  //! k_n = (4/3) E / (2 (1 - nu)), k_t = (8/3) G / (2 - nu).
  static SphereOnWall solid(double radius, double density, double youngs, double poisson, double shear, double gamma_n,
                            double gamma_t, double mu) {
    SphereOnWall s;
    s.radius = radius;
    s.mass = density * 4.0 / 3.0 * 3.14159265358979323846 * radius * radius * radius;
    s.inertia = 0.4 * s.mass * radius * radius;
    s.kn = (4.0 / 3.0) * youngs / (2.0 * (1.0 - poisson));
    s.kt = (8.0 / 3.0) * shear / (2.0 - poisson);
    s.gamma_n = gamma_n;
    s.gamma_t = gamma_t;
    s.mu = mu;
    return s;
  }
};

struct ContactState {
  double overlap = 0;  //!< h = r - (distance of the centre from the wall)
  double vn = 0;       //!< centre velocity along n (positive away from the wall)
  double vt = 0;       //!< centre velocity along x
  double spin = 0;     //!< angular velocity about z
  double delta = 0;    //!< tangential spring displacement along x
};

struct ContactForces {
  double normal = 0;      //!< F_n along n
  double trial = 0;       //!< uncapped tangential force
  double tangential = 0;  //!< F_t, the trial force on the Coulomb cone when it exceeds it
  double spring = 0;      //!< the spring's part of the trial force
  double cap = 0;         //!< mu |F_n|
  double lever = 0;       //!< r - h/2
  double slip = 0;        //!< contact-point velocity along x
};

//! The contact law at one state. The overlap enters a square root only through max(h, 0): the
//! last RK4 step of the contact (cut to end at h = 0) may probe a stage just past it.
inline ContactForces contact_forces(const SphereOnWall& p, const ContactState& s) {
  ContactForces f;
  const double h = s.overlap;
  f.lever = p.radius - 0.5 * h;
  f.slip = s.vt + s.spin * f.lever;
  f.normal = p.kn * p.radius * h - p.mass * p.gamma_n * s.vn;
  f.spring = -p.kt * std::sqrt(p.radius * std::max(h, 0.0)) * s.delta;
  f.trial = -p.gamma_t * p.mass * f.slip + f.spring;
  f.cap = p.mu * std::abs(f.normal);
  f.tangential = std::clamp(f.trial, -f.cap, f.cap);
  return f;
}

inline ContactState rate(const SphereOnWall& p, const ContactState& s) {
  const ContactForces f = contact_forces(p, s);
  return {-s.vn, f.normal / p.mass, f.tangential / p.mass, f.lever * f.tangential / p.inertia, f.slip};
}

inline ContactState advanced(const ContactState& s, const ContactState& d, double t) {
  return {s.overlap + t * d.overlap, s.vn + t * d.vn, s.vt + t * d.vt, s.spin + t * d.spin, s.delta + t * d.delta};
}

inline ContactState rk4_step(const SphereOnWall& p, const ContactState& s, double t) {
  const ContactState k1 = rate(p, s);
  const ContactState k2 = rate(p, advanced(s, k1, 0.5 * t));
  const ContactState k3 = rate(p, advanced(s, k2, 0.5 * t));
  const ContactState k4 = rate(p, advanced(s, k3, t));
  ContactState k;
  k.overlap = (k1.overlap + 2 * k2.overlap + 2 * k3.overlap + k4.overlap) / 6;
  k.vn = (k1.vn + 2 * k2.vn + 2 * k3.vn + k4.vn) / 6;
  k.vt = (k1.vt + 2 * k2.vt + 2 * k3.vt + k4.vt) / 6;
  k.spin = (k1.spin + 2 * k2.spin + 2 * k3.spin + k4.spin) / 6;
  k.delta = (k1.delta + 2 * k2.delta + 2 * k3.delta + k4.delta) / 6;
  return advanced(s, k, t);
}

//! The model's history rule: when the trial force exceeds the cap and the spring alone does
//! too, the spring is shrunk (never grown) to the cap; otherwise delta is left as it is.
inline void shrink_spring_to_cap(const SphereOnWall& p, ContactState& s) {
  const ContactForces f = contact_forces(p, s);
  if (std::abs(f.trial) > f.cap && std::abs(f.spring) > f.cap) s.delta *= f.cap / std::abs(f.spring);
}

struct Rebound {
  double vt = 0;        //!< centre velocity along x after the contact
  double vn = 0;        //!< centre velocity along n after the contact
  double spin = 0;      //!< angular velocity about z after the contact
  double slip = 0;      //!< contact-point velocity after the contact, vt + spin r
  double duration = 0;  //!< contact time
};

//! Integrates the contact from first touch (h = 0, approach speed vn > 0, no spin, no history)
//! until the overlap returns to 0, with RK4 steps of length `step`. The contact's start is
//! exact and its end is located by bisection on the length of the last step, so that the jumps
//! of the force at touch and release (the dashpots act at h = 0) cost no first-order error.
inline Rebound oblique_rebound(const SphereOnWall& p, double vt, double vn, double step) {
  ContactState s;
  s.vn = -vn;
  s.vt = vt;
  double t = 0;
  for (long k = 0; k < 100000000; ++k) {
    ContactState next = rk4_step(p, s, step);
    if (next.overlap > 0) {
      shrink_spring_to_cap(p, next);
      s = next;
      t += step;
      continue;
    }
    double inside = 0, outside = step;
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (inside + outside);
      (rk4_step(p, s, mid).overlap > 0 ? inside : outside) = mid;
    }
    s = rk4_step(p, s, outside);
    t += outside;
    return {s.vt, s.vn, s.spin, s.vt + s.spin * p.radius, t};
  }
  return {};  // not reached for a contact that ends (a Hooke contact always does)
}

}  // namespace granmix::test::reference
