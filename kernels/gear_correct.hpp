#pragma once
//! Gear corrector: the difference between the accelerations from the forces at the predicted
//! state and the predicted accelerations corrects every stored derivative. The fused variant
//! also predicts the next step while the values are in registers (the same operations in the
//! same order as a separate corrector and predictor, so results are identical; the state is
//! read and written once per step instead of twice).
#include <kernels/gear_predict.hpp>

namespace granmix {

//! x^(k) += gain[k] * delta for the six values of one column.
template <class R>
KOKKOS_FORCEINLINE_FUNCTION void gear_correct_column(GearColumnT<R>& c, const real (&gain)[6], const R& delta) {
  for (int k = 0; k < 6; ++k) c.q[k] += gain[k] * delta;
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
  DeviceGuard<mem> guard;
  GearFactors g;
  int n;

  //! Corrects (and predicts) the values j .. j + width(R) - 1 of the chunk that starts at flat
  //! offset j0 (value j is component j % 3 of particle j / 3); the chunk's arrays (forces,
  //! masses, guard bounds, squares) are flat in the same order. Returns whether one of the
  //! values tripped the position or finite check.
  template <bool PredictNext, class R, int Chunk>
  KOKKOS_FORCEINLINE_FUNCTION bool lanes(const GearFactors& gl, const int j, const int at,
                                         ChunkValues<Chunk>& c) const {
    using Ops = simd::Ops<R>;
    GearColumnT<R> t = load_column<R>(s, false, j), r = load_column<R>(s, true, j);
    gear_correct_column(t, gl.gx, Ops::load(c.force + at) / Ops::load(c.mass + at) - t.q[2]);
    gear_correct_column(r, gl.gw, Ops::load(c.torque + at) / Ops::load(c.inertia + at) - r.q[1]);
    // A NaN position also fails the inside test; report_tripped tells the two apart.
    const auto ok =
        inside(t.q[0], Ops::load(c.lo + at), Ops::load(c.hi + at)) && is_finite(t.q[1]) && is_finite(r.q[0]);
    Ops::store(c.speed_sq + at, t.q[1] * t.q[1]);
    c.keep_checked(at, t.q[0], t.q[1], r.q[0]);
    if (PredictNext) {
      gear_predict_column(t, gl);
      gear_predict_column(r, gl);
      const R u = t.q[0] - Ops::load(x_at_build.data() + j);
      Ops::store(c.disp_sq + at, u * u);
    }
    store_column<R>(s, false, j, t);
    store_column<R>(s, true, j, r);
    return simd::any(!ok);
  }

  template <bool PredictNext>
  KOKKOS_INLINE_FUNCTION real step(const int chunk) const {
    return finish_chunk<ExecSpace, PredictNext>(*this, g, chunk);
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
void gear_correct(const ExecSpace& space, const ParticleStore<typename ExecSpace::memory_space>& s,
                  const ForceSource& forces, const DeviceGuard<typename ExecSpace::memory_space>& guard,
                  const GearFactors& g) {
  Kokkos::parallel_for(
      "granmix::GearCorrect", Kokkos::RangePolicy<ExecSpace>(space, 0, step_chunks<ExecSpace>(s.size())),
      GearCorrect<ExecSpace, ForceSource>{s, forces, VecView<typename ExecSpace::memory_space>(), guard, g, s.size()});
}

//! Corrects the current step with the forces of `forces` and predicts the next; returns the
//! largest squared displacement since x_at_build after the prediction.
template <class ExecSpace, class ForceSource>
real gear_correct_predict(const ExecSpace& space, const ParticleStore<typename ExecSpace::memory_space>& s,
                          const ForceSource& forces, const VecView<typename ExecSpace::memory_space>& x_at_build,
                          const DeviceGuard<typename ExecSpace::memory_space>& guard, const GearFactors& g) {
  real max_disp2 = 0;
  Kokkos::parallel_reduce(
      "granmix::GearCorrectPredict", Kokkos::RangePolicy<ExecSpace>(space, 0, step_chunks<ExecSpace>(s.size())),
      GearCorrect<ExecSpace, ForceSource>{s, forces, x_at_build, guard, g, s.size()}, Kokkos::Max<real>(max_disp2));
  return max_disp2;
}

//! The same with the forces and torques in Views.
template <class ExecSpace>
void gear_correct(const ExecSpace& space, const ParticleStore<typename ExecSpace::memory_space>& s,
                  const VecView<typename ExecSpace::memory_space>& force,
                  const VecView<typename ExecSpace::memory_space>& torque,
                  const DeviceGuard<typename ExecSpace::memory_space>& guard, const GearFactors& g) {
  gear_correct(space, s, StoredForces<typename ExecSpace::memory_space>{force, torque}, guard, g);
}

template <class ExecSpace>
real gear_correct_predict(const ExecSpace& space, const ParticleStore<typename ExecSpace::memory_space>& s,
                          const VecView<typename ExecSpace::memory_space>& force,
                          const VecView<typename ExecSpace::memory_space>& torque,
                          const VecView<typename ExecSpace::memory_space>& x_at_build,
                          const DeviceGuard<typename ExecSpace::memory_space>& guard, const GearFactors& g) {
  return gear_correct_predict(space, s, StoredForces<typename ExecSpace::memory_space>{force, torque}, x_at_build,
                              guard, g);
}

}  // namespace granmix
