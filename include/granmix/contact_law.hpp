#pragma once
//! The paper's contact laws as pure inline functions, separate from any neighbor loop.
//!
//! Normal force (paper eqs. 2-3):
//!   Hooke: F_n = k_n r_ij h n - m_ij gamma_n v_n
//!   Hertz: F_n = k_n h sqrt(r_ij h) n - m_ij gamma_n v_n   (dimensionally consistent form: the
//!          paper prints k_n r h sqrt(r h), which has units of N m)
//! Tangential force (paper eq. 4): trial F_t = -gamma_t m_ij v_t - k_t sqrt(r_ij h) delta_t,
//! capped at mu |F_n|; at the cap (which the paper leaves open) delta_t is shrunk (never grown)
//! until the spring alone is within the cap.
//! delta_t grows by v_t dt per step (a new contact's first step optionally by v_t times the time since its touch).
//! k_n = (4/3) E / (2 (1 - nu)),  k_t = (8/3) G / (2 - nu)  (G is its own input: the paper's
//! Table 1 gives E = 1e7 Pa, nu = 0.2 and G = 3e6 Pa, not E / (2 (1 + nu)) = 4.17e6 Pa).
//!
//! Every expression is written so that swapping i and j (n -> -n, v_rel -> -v_rel,
//! delta -> -delta) negates the results exactly in IEEE arithmetic: a full neighbor list then
//! keeps two exactly opposite copies of each contact's history.
#include <granmix/simd.hpp>
#include <granmix/simd_vec.hpp>
#include <granmix/types.hpp>

namespace granmix {

//! Material constants of one contact kind (particle-particle or particle-wall).
struct ContactParams {
  real kn = 0;       //!< normal stiffness coefficient [Pa]
  real kt = 0;       //!< tangential stiffness coefficient [Pa]
  real gamma_n = 0;  //!< normal dissipation [1/s]
  real gamma_t = 0;  //!< tangential dissipation [1/s]
  real mu = 0;       //!< Coulomb friction coefficient
  //! A new contact's first tangential displacement is v_t times the time since the touch
  //! (h / -v_n, at most dt) instead of v_t dt (scene contact.tangential_start = "touch").
  bool tangential_from_touch = false;

  //! Stiffness coefficients from the paper's formulas.
  static ContactParams from_material(real youngs, real poisson, real shear, real gamma_n, real gamma_t, real mu) {
    ContactParams p;
    p.kn = (4.0 / 3.0) * youngs / (2.0 * (1.0 - poisson));
    p.kt = (8.0 / 3.0) * shear / (2.0 - poisson);
    p.gamma_n = gamma_n;
    p.gamma_t = gamma_t;
    p.mu = mu;
    return p;
  }
};

//! Linear (Hooke) elastic normal force magnitude k_n r h.
struct HookeNormal {
  static constexpr const char* name = "hooke";
  template <class R>
  KOKKOS_FORCEINLINE_FUNCTION static R elastic(real kn, const R& r_eff, const R& h) {
    return kn * r_eff * h;
  }
};

//! Hertz elastic normal force magnitude k_n h sqrt(r h).
struct HertzNormal {
  static constexpr const char* name = "hertz";
  template <class R>
  KOKKOS_FORCEINLINE_FUNCTION static R elastic(real kn, const R& r_eff, const R& h) {
    return kn * h * simd::sqrt(r_eff * h);
  }
};

//! Result of one contact evaluation, seen from particle i.
template <class R>
struct ContactForceT {
  Vec3T<R> force;       //!< total contact force on i
  Vec3T<R> tangential;  //!< tangential part (the only part with a torque about i's centre)
};
using ContactForce = ContactForceT<real>;

//! Evaluates touching contacts (h > 0) and advances their tangential displacement `delta`
//! (in/out) by one step of length dt: one contact for R = double, one per lane for a pack.
//! n: unit normal pointing toward i; v_rel: velocity of i relative to its partner at the contact point.
template <class Normal, class R>
KOKKOS_FORCEINLINE_FUNCTION ContactForceT<R> evaluate_contact(const ContactParams& p, const R& h, const Vec3T<R>& n,
                                                              const R& r_eff, const R& m_eff, const Vec3T<R>& v_rel,
                                                              Vec3T<R>& delta, real dt) {
  const R vn = dot(v_rel, n);
  const Vec3T<R> vt = v_rel - vn * n;

  // Keep the history in the current tangent plane, preserving its length: d = f (delta - s n)
  // with s = delta.n and f = sqrt(|delta|^2 / (|delta|^2 - s^2)) = 1 / sqrt(1 - x), x = s^2 / |delta|^2.
  // The normal turns little per step, so x is tiny in a lasting contact; there the series
  // 1 + x/2 + 3x^2/8 (error 5x^3/16 < 1e-16 for x < 1e-5) replaces the square root, the
  // longest dependency chain of the contact loop where it runs (perf/results/2026-12-13/HISTORY.md,
  // "2026-12-13: sampling profile of ComputeForces").
  const R delta_len2 = norm2(delta);
  const R s = dot(delta, n);
  Vec3T<R> d = delta - s * n;
  const R proj_len2 = norm2(d);
  const simd::Mask<R> rescale = proj_len2 > 0.0 && proj_len2 != delta_len2;
  if (simd::any(rescale)) {
    const R x = (s * s) / delta_len2;
    const simd::Mask<R> near_plane = x < 1e-5;
    R f = 1.0 + x * (0.5 + 0.375 * x);
    if (simd::any(rescale && !near_plane)) f = simd::select(near_plane, f, simd::sqrt(delta_len2 / proj_len2));
    const Vec3T<R> scaled = f * d;
    d = simd::select(rescale, scaled, d);
  }
  // The displacement grows by v_t over the step. A new contact (no history yet) began between
  // two steps: from its touch, the overlap has grown at the approach speed for h / -v_n, which
  // tangential_from_touch takes as its first increment's duration (the usual update charges
  // the whole step: the spring starts up to v_t dt too long; perf/RESULTS.md, "Speed against
  // error", measures what each choice costs in an oblique impact's rebound).
  Vec3T<R> increment = dt * vt;
  if (p.tangential_from_touch) {
    const simd::Mask<R> fresh = delta_len2 == 0.0 && vn < 0.0;
    if (simd::any(fresh)) {
      const R since = h / simd::select(fresh, -vn, R(1.0));
      increment = simd::select(fresh && since < dt, since * vt, increment);
    }
  }
  d = d + increment;

  const R fn = Normal::elastic(p.kn, r_eff, h) - m_eff * p.gamma_n * vn;
  const R kt_eff = p.kt * simd::sqrt(r_eff * h);
  const Vec3T<R> damp_t = (p.gamma_t * m_eff) * vt;
  Vec3T<R> ft = -(damp_t + kt_eff * d);

  const R ft2 = norm2(ft);
  const R cap = p.mu * simd::fabs(fn);
  const simd::Mask<R> sliding = ft2 > cap * cap;
  if (simd::any(sliding)) {
    // Sliding: the force goes onto the Coulomb cone. The spring is kept from winding up by
    // shrinking it, never growing it, until it alone does not exceed the cap. (Setting it to
    // carry the whole capped force would charge elastic energy that no deformation paid for,
    // which a damped bed then never loses; subtracting the dashpot part from it, as some
    // codes do, pre-loads it against the slip and flips the friction force once
    // k_t sqrt(r h) grows during loading.)
    const Vec3T<R> capped = (cap / simd::sqrt(ft2)) * ft;
    ft = simd::select(sliding, capped, ft);
    const R spring2 = kt_eff * kt_eff * norm2(d);
    const simd::Mask<R> shrink = sliding && spring2 > cap * cap;
    if (simd::any(shrink)) {
      const Vec3T<R> shrunk = (cap / simd::sqrt(spring2)) * d;
      d = simd::select(shrink, shrunk, d);
    }
  }
  delta = d;
  return {fn * n + ft, ft};
}

//! Reduced (effective) radius and mass of a pair; commutative, so exact under i <-> j.
KOKKOS_INLINE_FUNCTION real reduced(real a, real b) { return a * b / (a + b); }

}  // namespace granmix
