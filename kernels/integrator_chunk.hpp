#pragma once
//! What the integrators' per-step passes share: they work on chunks of consecutive particles,
//! each field of a chunk one contiguous run of 3 kStepChunk values (VecView rows, component d
//! of particle i at flat offset 3 i + d), in SIMD packs over the run with the same operations
//! per value as one value at a time. Here: the chunk size of each execution space, the chunk's
//! gathered inputs (forces, masses, guard bounds) flat like the state, the per-particle sums of
//! squared components, the stability guard's checks and their rare report path, and the two
//! frames every pass runs in (start_chunk: Gear's predictor, Verlet's kick and drift;
//! finish_chunk: Gear's corrector, Verlet's last kick, each optionally fused with the next
//! step's start), so that a pass only says what it does to one pack of values.
#include <granmix/guard.hpp>
#include <granmix/particles.hpp>
#include <granmix/simd.hpp>
#include <granmix/types.hpp>

namespace granmix {

//! Particles per work item of an integrator pass. A CPU thread takes 8: its SIMD packs run
//! over the chunk's 24 values of each field. A GPU thread takes one: its 3 values and the
//! chunk's inputs stay in registers, not in arrays of local memory. Each particle's arithmetic
//! is the same either way (the chunk only groups it), and the passes' reduction is a maximum,
//! exact in any order: the chunk size changes no result.
template <class ExecSpace>
struct StepChunk {
  static constexpr int size = 8;
};
#ifdef KOKKOS_ENABLE_CUDA
template <>
struct StepChunk<Kokkos::Cuda> {
  static constexpr int size = 1;
};
#endif
template <class ExecSpace>
constexpr int kStepChunk = StepChunk<ExecSpace>::size;

//! Work items of a pass over n particles.
template <class ExecSpace>
KOKKOS_INLINE_FUNCTION int step_chunks(int n) {
  return (n + kStepChunk<ExecSpace> - 1) / kStepChunk<ExecSpace>;
}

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
template <int Chunk>
struct ChunkValues {
  real force[3 * Chunk], torque[3 * Chunk], mass[3 * Chunk], inertia[3 * Chunk];
  real lo[3 * Chunk], hi[3 * Chunk];
  real speed_sq[3 * Chunk], disp_sq[3 * Chunk];
  real checked_x[3 * Chunk], checked_v[3 * Chunk], checked_w[3 * Chunk];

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
template <class Mem, int Chunk>
KOKKOS_INLINE_FUNCTION void report_tripped(const ParticleStore<Mem>& s, const DeviceGuard<Mem>& guard,
                                           const ChunkValues<Chunk>& c, const int begin, const int end,
                                           const real* speed2) {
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

//! The frame of a pass that starts a step (Gear's predictor, Verlet's kick and drift) over one
//! chunk of `pass` (which has n, the particle count): pass.values<R>(factors, j, x_built, u2)
//! for the chunk's values j in packs, then for the rest one by one, each writing the squared
//! displacements since x_built of its values to u2; returns the largest |x - x_built|^2 of the
//! chunk's particles. factors is a copy: stores to double arrays could alias a member.
template <class ExecSpace, class Pass, class Factors>
KOKKOS_FORCEINLINE_FUNCTION real start_chunk(const Pass& pass, const Factors factors, const real* x_built,
                                             const int chunk) {
  using Pack = simd::PackFor<ExecSpace>;
  constexpr int W = simd::width<Pack>, C = kStepChunk<ExecSpace>;
  const int begin = chunk * C, end = begin + C < pass.n ? begin + C : pass.n;
  const int j0 = 3 * begin, j1 = 3 * end;
  real u2[3 * C];  // the squared displacement of each value of the chunk
  int j = j0;
  for (; j + W <= j1; j += W) pass.template values<Pack>(factors, j, x_built, u2 + (j - j0));
  for (; j < j1; ++j) pass.template values<real>(factors, j, x_built, u2 + (j - j0));
  real disp2[C];
  sum_components(u2, end - begin, disp2);
  real worst = 0;
  for (int l = 0; l < end - begin; ++l)
    if (disp2[l] > worst) worst = disp2[l];
  return worst;
}

//! The frame of a pass that ends a step (Gear's corrector, Verlet's last kick), with StartNext
//! the next step's start fused, over one chunk of `pass` (which has s, forces, guard and n):
//! the chunk's inputs gathered (ChunkValues), pass.lanes<StartNext, R>(factors, j, at, c) for
//! its values j (at = j's offset in the chunk) in packs, then for the rest one by one, each
//! returning whether a value failed the position or finite check; the corrected speeds
//! checked against the guard's limit, a trip reported; returns, with StartNext, the largest
//! squared displacement since x_at_build after the start (else 0).
template <class ExecSpace, bool StartNext, class Pass, class Factors>
KOKKOS_FORCEINLINE_FUNCTION real finish_chunk(const Pass& pass, const Factors factors, const int chunk) {
  using Pack = simd::PackFor<ExecSpace>;
  constexpr int W = simd::width<Pack>, C = kStepChunk<ExecSpace>;
  const int begin = chunk * C, end = begin + C < pass.n ? begin + C : pass.n;
  const int m = end - begin, j0 = 3 * begin, j1 = 3 * end;
  ChunkValues<C> c;
  c.fill(pass.s, pass.forces, pass.guard.limits, begin, end);
  bool tripped = false;
  int j = j0;
  for (; j + W <= j1; j += W) tripped |= pass.template lanes<StartNext, Pack>(factors, j, j - j0, c);
  for (; j < j1; ++j) tripped |= pass.template lanes<StartNext, real>(factors, j, j - j0, c);
  // The corrected |v|^2 (the speed guard) and, after the start, |x - x_at_build|^2.
  real speed2[C], disp2[C];
  sum_components(c.speed_sq, m, speed2);
  const real max_speed_sq = pass.guard.limits.speed_sq;
  for (int l = 0; l < m; ++l) tripped |= speed2[l] > max_speed_sq;
  if (tripped) report_tripped(pass.s, pass.guard, c, begin, end, speed2);
  real worst = 0;
  if (StartNext) {
    sum_components(c.disp_sq, m, disp2);
    for (int l = 0; l < m; ++l)
      if (disp2[l] > worst) worst = disp2[l];
  }
  return worst;
}

}  // namespace granmix
