#pragma once
//! Gear corrector: the difference between the accelerations from the forces at the predicted
//! state and the predicted accelerations corrects every stored derivative. The fused variant
//! also predicts the next step while the values are in registers (the same operations in the
//! same order as a separate corrector and predictor, so results are identical; the state is
//! read and written once per step instead of twice).
#include "gear_predict.hpp"

namespace granmix {

//! x^(k) += gain[k] * delta for the six values of one column.
template <class R>
KOKKOS_FORCEINLINE_FUNCTION void gear_correct_column(GearColumnT<R>& c, const real (&gain)[6], const R& delta) {
  for (int k = 0; k < 6; ++k) c.q[k] += gain[k] * delta;
}

//! x - x is zero for finite x, NaN for NaN and Inf.
template <class R>
KOKKOS_FORCEINLINE_FUNCTION auto is_finite(const R& x) {
  return x - x == 0.0;
}

//! The force source of a corrector pass whose forces were computed before, in Views.
template <class Mem>
struct StoredForces {
  VecView<Mem> force, torque;
  KOKKOS_FORCEINLINE_FUNCTION void operator()(const int i, Vec3& f, Vec3& t) const {
    f = load(force, i);
    t = load(torque, i);
  }
};

//! ForceSource gives particle i's force and torque: StoredForces, or the force gather itself
//! (GatherForces, gather_forces.hpp), which the step loop fuses into this pass so that a step
//! is two launches (contacts, then gather-correct-predict) and the forces never go to memory.
template <class ExecSpace, class ForceSource>
struct GearCorrect {
  using mem = typename ExecSpace::memory_space;
  ParticleStore<mem> s;
  ForceSource forces;
  VecView<mem> x_at_build;
  GuardViews<mem> guard;
  GearFactors g;
  Vec3 guard_lo, guard_hi;  //!< a corrected position outside this box trips the guard
  int n;

  template <class R>
  KOKKOS_FORCEINLINE_FUNCTION static auto inside(const R& c, real lo, real hi) {
    return c >= lo && c <= hi;
  }

  //! Corrects (and predicts) component d of the particles i .. i + width(R) - 1 of a chunk
  //! that starts at `begin`; returns whether one of them tripped the position or finite check.
  template <bool PredictNext, class R>
  KOKKOS_FORCEINLINE_FUNCTION bool lanes(const GearFactors& gl, const int begin, const int i, const int d, const real lo,
                                         const real hi, const real* force_d, const real* torque_d, real* disp2,
                                         real* speed2) const {
    using Ops = simd::Ops<R>;
    GearColumnT<R> t = load_column<R>(s, false, i, d), r = load_column<R>(s, true, i, d);
    gear_correct_column(t, gl.gx, Ops::load(force_d + (i - begin)) / Ops::load(&s.mass(i)) - t.q[2]);
    gear_correct_column(r, gl.gw, Ops::load(torque_d + (i - begin)) / Ops::load(&s.inertia(i)) - r.q[1]);
    // A NaN position also fails the inside test; report() tells the two apart.
    const auto ok = inside(t.q[0], lo, hi) && is_finite(t.q[1]) && is_finite(r.q[0]);
    Ops::store(speed2 + (i - begin), Ops::load(speed2 + (i - begin)) + t.q[1] * t.q[1]);
    if (PredictNext) {
      gear_predict_column(t, gl);
      gear_predict_column(r, gl);
      const R u = t.q[0] - Ops::load(&x_at_build(i, d));
      Ops::store(disp2 + (i - begin), Ops::load(disp2 + (i - begin)) + u * u);
    }
    store_column<R>(s, false, i, d, t);
    store_column<R>(s, true, i, d, r);
    return simd::any(!ok);
  }

  template <bool PredictNext>
  KOKKOS_INLINE_FUNCTION real step(const int chunk) const {
    using Pack = simd::PackFor<ExecSpace>;
    constexpr int W = simd::width<Pack>;
    const GearFactors gl = g;  // local: stores to double arrays could alias a member
    const int begin = chunk * kGearChunk, end = begin + kGearChunk < n ? begin + kGearChunk : n;
    real disp2[kGearChunk] = {};
    real speed2[kGearChunk] = {};  // corrected |v|^2: the speed guard costs one multiply-add per component
    const real lo[3] = {guard_lo.x, guard_lo.y, guard_lo.z}, hi[3] = {guard_hi.x, guard_hi.y, guard_hi.z};
    // The chunk's forces and torques, one column per component (read by the packs below).
    real force[3][kGearChunk], torque[3][kGearChunk];
    for (int i = begin; i < end; ++i) {
      Vec3 f, t;
      forces(i, f, t);
      force[0][i - begin] = f.x, force[1][i - begin] = f.y, force[2][i - begin] = f.z;
      torque[0][i - begin] = t.x, torque[1][i - begin] = t.y, torque[2][i - begin] = t.z;
    }
    bool tripped = false;
    for (int d = 0; d < 3; ++d) {
      // Packs over the chunk (the same operations per particle as one at a time), then the
      // particles of a partial last chunk one by one.
      int i = begin;
      for (; i + W <= end; i += W)
        tripped |= lanes<PredictNext, Pack>(gl, begin, i, d, lo[d], hi[d], force[d], torque[d], disp2, speed2);
      for (; i < end; ++i) tripped |= lanes<PredictNext, real>(gl, begin, i, d, lo[d], hi[d], force[d], torque[d], disp2, speed2);
    }
    const real max_speed_sq = guard.max_speed_sq;
    for (int l = 0; l < kGearChunk; ++l) tripped |= speed2[l] > max_speed_sq;
    if (tripped) report(begin, end, speed2);
    real worst = 0;
    for (int l = 0; l < kGearChunk; ++l)
      if (disp2[l] > worst) worst = disp2[l];
    return worst;
  }

  //! The rare path: find which particles of the chunk tripped, after the fact. speed2 holds
  //! the corrected |v|^2 the trip test saw (the store may already hold the next prediction).
  KOKKOS_INLINE_FUNCTION void report(const int begin, const int end, const real* speed2) const {
    for (int i = begin; i < end; ++i) {
      bool finite = true, in = true;
      for (int d = 0; d < 3; ++d) {
        const real lo = d == 0 ? guard_lo.x : (d == 1 ? guard_lo.y : guard_lo.z);
        const real hi = d == 0 ? guard_hi.x : (d == 1 ? guard_hi.y : guard_hi.z);
        finite = finite && is_finite(s.x(i, d)) && is_finite(s.v(i, d)) && is_finite(s.w(i, d));
        in = in && inside(s.x(i, d), lo, hi);
      }
      if (!finite) {
        Kokkos::atomic_fetch_or(&guard.flags(), static_cast<int>(kErrorNonFinite));
        Kokkos::atomic_fetch_max(&guard.offender(0), s.gid(i));
      } else if (!in) {
        Kokkos::atomic_fetch_or(&guard.flags(), static_cast<int>(kErrorOutside));
        Kokkos::atomic_fetch_max(&guard.offender(1), s.gid(i));
      }
      if (finite && speed2[i - begin] > guard.max_speed_sq) {
        Kokkos::atomic_fetch_or(&guard.flags(), static_cast<int>(kErrorSpeed));
        Kokkos::atomic_fetch_max(&guard.speed_offender(), s.gid(i));
      }
    }
  }

  //! Correct only.
  KOKKOS_INLINE_FUNCTION void operator()(const int chunk) const { step<false>(chunk); }
  //! Correct this step, then predict the next one.
  KOKKOS_INLINE_FUNCTION void operator()(const int chunk, real& max_disp2) const {
    const real disp2 = step<true>(chunk);
    if (disp2 > max_disp2) max_disp2 = disp2;
  }
};

//! Corrects the current step with the forces of `forces` (a ForceSource).
template <class ExecSpace, class ForceSource>
void gear_correct(const ExecSpace& space, const ParticleStore<typename ExecSpace::memory_space>& s, const ForceSource& forces,
                  const GuardViews<typename ExecSpace::memory_space>& guard, const GearFactors& g, const Vec3& guard_lo,
                  const Vec3& guard_hi) {
  Kokkos::parallel_for("granmix::GearCorrect", Kokkos::RangePolicy<ExecSpace>(space, 0, gear_chunks(s.size())),
                       GearCorrect<ExecSpace, ForceSource>{s, forces, VecView<typename ExecSpace::memory_space>(), guard, g,
                                                           guard_lo, guard_hi, s.size()});
}

//! Corrects the current step with the forces of `forces` and predicts the next; returns the
//! largest squared displacement since x_at_build after the prediction.
template <class ExecSpace, class ForceSource>
real gear_correct_predict(const ExecSpace& space, const ParticleStore<typename ExecSpace::memory_space>& s,
                          const ForceSource& forces, const VecView<typename ExecSpace::memory_space>& x_at_build,
                          const GuardViews<typename ExecSpace::memory_space>& guard, const GearFactors& g,
                          const Vec3& guard_lo, const Vec3& guard_hi) {
  real max_disp2 = 0;
  Kokkos::parallel_reduce("granmix::GearCorrectPredict", Kokkos::RangePolicy<ExecSpace>(space, 0, gear_chunks(s.size())),
                          GearCorrect<ExecSpace, ForceSource>{s, forces, x_at_build, guard, g, guard_lo, guard_hi, s.size()},
                          Kokkos::Max<real>(max_disp2));
  return max_disp2;
}

//! The same with the forces and torques in Views.
template <class ExecSpace>
void gear_correct(const ExecSpace& space, const ParticleStore<typename ExecSpace::memory_space>& s,
                  const VecView<typename ExecSpace::memory_space>& force, const VecView<typename ExecSpace::memory_space>& torque,
                  const GuardViews<typename ExecSpace::memory_space>& guard, const GearFactors& g, const Vec3& guard_lo,
                  const Vec3& guard_hi) {
  gear_correct(space, s, StoredForces<typename ExecSpace::memory_space>{force, torque}, guard, g, guard_lo, guard_hi);
}

template <class ExecSpace>
real gear_correct_predict(const ExecSpace& space, const ParticleStore<typename ExecSpace::memory_space>& s,
                          const VecView<typename ExecSpace::memory_space>& force,
                          const VecView<typename ExecSpace::memory_space>& torque,
                          const VecView<typename ExecSpace::memory_space>& x_at_build,
                          const GuardViews<typename ExecSpace::memory_space>& guard, const GearFactors& g,
                          const Vec3& guard_lo, const Vec3& guard_hi) {
  return gear_correct_predict(space, s, StoredForces<typename ExecSpace::memory_space>{force, torque}, x_at_build, guard, g,
                              guard_lo, guard_hi);
}

}  // namespace granmix
