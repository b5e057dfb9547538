#pragma once
//! What the integrators' per-step passes share: they work on chunks of consecutive particles,
//! each field of a chunk one contiguous run of 3 kStepChunk values (VecView rows, component d
//! of particle i at flat offset 3 i + d), in SIMD packs over the run with the same operations
//! per value as one value at a time. Here: the chunk size, the chunk's gathered inputs (forces,
//! masses, guard bounds) flat like the state, the per-particle sums of squared components, and
//! the stability guard's checks and their rare report path.
#include <granmix/guard.hpp>
#include <granmix/particles.hpp>
#include <granmix/simd.hpp>
#include <granmix/types.hpp>

namespace granmix {

constexpr int kStepChunk = 8;
KOKKOS_INLINE_FUNCTION int step_chunks(int n) { return (n + kStepChunk - 1) / kStepChunk; }

//! x - x is zero for finite x, NaN for NaN and Inf.
template <class R>
KOKKOS_FORCEINLINE_FUNCTION auto is_finite(const R& x) {
  return x - x == 0.0;
}

template <class R, class B>
KOKKOS_FORCEINLINE_FUNCTION auto inside(const R& c, const B& lo, const B& hi) {
  return c >= lo && c <= hi;
}

//! |a|^2 of each particle of a chunk from the squares of its components (flat, 3 per particle),
//! summed as (0 + a_x^2) + a_y^2 + a_z^2: the order of a sum over the components.
KOKKOS_FORCEINLINE_FUNCTION void sum_components(const real* sq, const int particles, real* out) {
  for (int l = 0; l < particles; ++l) {
    real s = 0;
    for (int d = 0; d < 3; ++d) s += sq[3 * l + d];
    out[l] = s;
  }
}

//! A chunk's per-value inputs and outputs, flat (3 per particle, like the state): the forces
//! and torques of the step with the masses and inertias repeated per component, the guard's
//! bounds per component, the squares the guard and the skin criterion sum per particle, and
//! the position, velocity and spin the guard checked (the store may hold the next step's by
//! the time a trip is reported).
struct ChunkValues {
  real force[3 * kStepChunk], torque[3 * kStepChunk], mass[3 * kStepChunk], inertia[3 * kStepChunk];
  real lo[3 * kStepChunk], hi[3 * kStepChunk];
  real speed_sq[3 * kStepChunk], disp_sq[3 * kStepChunk];
  real checked_x[3 * kStepChunk], checked_v[3 * kStepChunk], checked_w[3 * kStepChunk];

  //! Keeps the values the guard checks for the report (values at .. at + width(R) - 1).
  template <class R>
  KOKKOS_FORCEINLINE_FUNCTION void keep_checked(const int at, const R& x, const R& v, const R& w) {
    simd::Ops<R>::store(checked_x + at, x);
    simd::Ops<R>::store(checked_v + at, v);
    simd::Ops<R>::store(checked_w + at, w);
  }

  //! Gathers particles begin .. end - 1 from a ForceSource (forces(i, f, t)), the store and
  //! the guard's box.
  template <class Mem, class ForceSource>
  KOKKOS_FORCEINLINE_FUNCTION void fill(const ParticleStore<Mem>& s, const ForceSource& forces,
                                        const GuardLimits& guard, const int begin, const int end) {
    const real lo3[3] = {guard.lo.x, guard.lo.y, guard.lo.z}, hi3[3] = {guard.hi.x, guard.hi.y, guard.hi.z};
    for (int l = 0; l < end - begin; ++l) {
      const int i = begin + l;
      Vec3 f, t;
      forces(i, f, t);
      const real fv[3] = {f.x, f.y, f.z}, tv[3] = {t.x, t.y, t.z};
      const real mi = s.mass(i), ii = s.inertia(i);
      for (int d = 0; d < 3; ++d) {
        force[3 * l + d] = fv[d], torque[3 * l + d] = tv[d];
        mass[3 * l + d] = mi, inertia[3 * l + d] = ii;
        lo[3 * l + d] = lo3[d], hi[3 * l + d] = hi3[d];
      }
    }
  }
};

//! The rare path of an integrator pass: find which particles of the chunk tripped the guard,
//! after the fact, from the values the trip test saw (c.checked_*, speed2: the store may
//! already hold the next step's).
template <class Mem>
KOKKOS_INLINE_FUNCTION void report_tripped(const ParticleStore<Mem>& s, const DeviceGuard<Mem>& guard,
                                           const ChunkValues& c, const int begin, const int end, const real* speed2) {
  for (int i = begin; i < end; ++i) {
    bool finite = true, in = true;
    for (int d = 0; d < 3; ++d) {
      const int at = 3 * (i - begin) + d;
      finite = finite && is_finite(c.checked_x[at]) && is_finite(c.checked_v[at]) && is_finite(c.checked_w[at]);
      in = in && inside(c.checked_x[at], c.lo[at], c.hi[at]);
    }
    if (!finite)
      guard.record_nonfinite(s.gid(i));
    else if (!in)
      guard.record_outside(s.gid(i));
    if (finite && speed2[i - begin] > guard.limits.speed_sq) guard.record_speed(s.gid(i));
  }
}

}  // namespace granmix
