#pragma once
//! Velocity Verlet for translation and rotation (kick-drift-kick, the scheme of LAMMPS's
//! fix nve/sphere; Allen & Tildesley, "Computer Simulation of Liquids", 1987, sec. 3.2.1):
//!
//!   v(t + dt/2) = v(t) + dt/2 a(t),   w(t + dt/2) = w(t) + dt/2 dw/dt(t)
//!   x(t + dt)   = x(t) + dt v(t + dt/2)
//!   forces at x(t + dt), with the half-step velocities (the damping and friction see them)
//!   a(t + dt) = F / m,   dw/dt(t + dt) = T / I
//!   v(t + dt)   = v(t + dt/2) + dt/2 a(t + dt),   the same for w.
//!
//! Its state is x, v, w and the two accelerations (stored in d2x and d1w, as Gear's): five of
//! Gear-6's twelve fields, which is what its passes read and write. The end of one step and the
//! start of the next are one pass (kick, then kick and drift: the same operations in the same
//! order as two passes), so a step is two launches, as with Gear; between advance() calls the
//! state is at a whole step (velocities kicked), which is what rows, checkpoints and restarts see.
#include <granmix/particles.hpp>
#include <granmix/simd.hpp>
#include <granmix/verlet.hpp>

#include <kernels/integrator_chunk.hpp>

namespace granmix {

//! The start of a step (half kick and drift) for the values j .. j + width(R) - 1; returns the
//! squared displacements since x_at_build per value (in u2).
template <class R, class Mem>
KOKKOS_FORCEINLINE_FUNCTION void verlet_kick_drift(const ParticleStore<Mem>& s, const VerletFactors& f,
                                                   const real* x_built, const int j, real* u2) {
  using Ops = simd::Ops<R>;
  const R v = Ops::load(s.v.data() + j) + f.half_dt * Ops::load(s.d2x.data() + j);
  const R x = Ops::load(s.x.data() + j) + f.dt * v;
  const R w = Ops::load(s.w.data() + j) + f.half_dt * Ops::load(s.d1w.data() + j);
  Ops::store(s.v.data() + j, v);
  Ops::store(s.x.data() + j, x);
  Ops::store(s.w.data() + j, w);
  const R u = x - Ops::load(x_built + j);
  Ops::store(u2, u * u);
}

//! The first half kick and drift of an advance() call: the state is at a whole step.
template <class ExecSpace>
struct VerletStart {
  using mem = typename ExecSpace::memory_space;
  ParticleStore<mem> s;
  VecView<mem> x_at_build;
  VerletFactors f;
  int n;

  template <class R>
  KOKKOS_FORCEINLINE_FUNCTION void values(const VerletFactors& fl, const int j, const real* x_built, real* u2) const {
    verlet_kick_drift<R>(s, fl, x_built, j, u2);
  }

  KOKKOS_INLINE_FUNCTION void operator()(const int chunk, real& max_disp2) const {
    const real disp2 = start_chunk<ExecSpace>(*this, f, x_at_build.data(), chunk);
    if (disp2 > max_disp2) max_disp2 = disp2;
  }
};

//! The end of a step (accelerations from the forces, the second half kick, the guard's checks),
//! and with StartNext the next step's half kick and drift.
template <class ExecSpace, class ForceSource>
struct VerletFinish {
  using mem = typename ExecSpace::memory_space;
  ParticleStore<mem> s;
  ForceSource forces;
  VecView<mem> x_at_build;
  DeviceGuard<mem> guard;
  VerletFactors f;
  int n;

  template <bool StartNext, class R, int Chunk>
  KOKKOS_FORCEINLINE_FUNCTION bool lanes(const VerletFactors& fl, const int j, const int at,
                                         ChunkValues<Chunk>& c) const {
    using Ops = simd::Ops<R>;
    const R a = Ops::load(c.force + at) / Ops::load(c.mass + at);
    const R alpha = Ops::load(c.torque + at) / Ops::load(c.inertia + at);
    R v = Ops::load(s.v.data() + j) + fl.half_dt * a;
    R w = Ops::load(s.w.data() + j) + fl.half_dt * alpha;
    R x = Ops::load(s.x.data() + j);
    const auto ok = inside(x, Ops::load(c.lo + at), Ops::load(c.hi + at)) && is_finite(v) && is_finite(w);
    Ops::store(c.speed_sq + at, v * v);
    c.keep_checked(at, x, v, w);
    if (StartNext) {
      v = v + fl.half_dt * a;
      w = w + fl.half_dt * alpha;
      x = x + fl.dt * v;
      const R u = x - Ops::load(x_at_build.data() + j);
      Ops::store(c.disp_sq + at, u * u);
      Ops::store(s.x.data() + j, x);
    }
    Ops::store(s.d2x.data() + j, a);
    Ops::store(s.d1w.data() + j, alpha);
    Ops::store(s.v.data() + j, v);
    Ops::store(s.w.data() + j, w);
    return simd::any(!ok);
  }

  template <bool StartNext>
  KOKKOS_INLINE_FUNCTION real step(const int chunk) const {
    return finish_chunk<ExecSpace, StartNext>(*this, f, chunk);
  }

  //! Finish the step only.
  KOKKOS_INLINE_FUNCTION void operator()(const int chunk) const { step<false>(chunk); }
  //! Finish this step, then start the next one.
  KOKKOS_INLINE_FUNCTION void operator()(const int chunk, real& max_disp2) const {
    const real disp2 = step<true>(chunk);
    if (disp2 > max_disp2) max_disp2 = disp2;
  }
};

//! Starts a step for all particles; returns the largest squared displacement since x_at_build.
template <class ExecSpace>
real verlet_start(const ExecSpace& space, const ParticleStore<typename ExecSpace::memory_space>& s,
                  const VecView<typename ExecSpace::memory_space>& x_at_build, const VerletFactors& f) {
  real max_disp2 = 0;
  Kokkos::parallel_reduce("granmix::VerletStart",
                          Kokkos::RangePolicy<ExecSpace>(space, 0, step_chunks<ExecSpace>(s.size())),
                          VerletStart<ExecSpace>{s, x_at_build, f, s.size()}, Kokkos::Max<real>(max_disp2));
  return max_disp2;
}

//! Finishes the current step with the forces of `forces` (a ForceSource, gear_correct.hpp).
template <class ExecSpace, class ForceSource>
void verlet_finish(const ExecSpace& space, const ParticleStore<typename ExecSpace::memory_space>& s,
                   const ForceSource& forces, const DeviceGuard<typename ExecSpace::memory_space>& guard,
                   const VerletFactors& f) {
  Kokkos::parallel_for(
      "granmix::VerletFinish", Kokkos::RangePolicy<ExecSpace>(space, 0, step_chunks<ExecSpace>(s.size())),
      VerletFinish<ExecSpace, ForceSource>{s, forces, VecView<typename ExecSpace::memory_space>(), guard, f, s.size()});
}

//! Finishes the current step and starts the next; returns the largest squared displacement
//! since x_at_build after the drift.
template <class ExecSpace, class ForceSource>
real verlet_finish_start(const ExecSpace& space, const ParticleStore<typename ExecSpace::memory_space>& s,
                         const ForceSource& forces, const VecView<typename ExecSpace::memory_space>& x_at_build,
                         const DeviceGuard<typename ExecSpace::memory_space>& guard, const VerletFactors& f) {
  real max_disp2 = 0;
  Kokkos::parallel_reduce(
      "granmix::VerletFinishStart", Kokkos::RangePolicy<ExecSpace>(space, 0, step_chunks<ExecSpace>(s.size())),
      VerletFinish<ExecSpace, ForceSource>{s, forces, x_at_build, guard, f, s.size()}, Kokkos::Max<real>(max_disp2));
  return max_disp2;
}

}  // namespace granmix
