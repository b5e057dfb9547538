#pragma once
//! Forces and torques of one step: contacts once per pair (pair_forces), then the per-particle
//! sums with walls, bar and gravity (gather_forces).
#include "gather_forces.hpp"
#include "pair_forces.hpp"

namespace granmix {

template <class ExecSpace, class Normal, bool WithBar>
void compute_forces(const ExecSpace& space, const ParticleStore<typename ExecSpace::memory_space>& s,
                    const NeighborList<typename ExecSpace::memory_space>& list, const VecView<typename ExecSpace::memory_space>& force,
                    const VecView<typename ExecSpace::memory_space>& torque,
                    const GuardViews<typename ExecSpace::memory_space>& guard, const ForceParams& params) {
  const int n = s.size();
  Kokkos::parallel_for("granmix::PairForces", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
                       PairForces<ExecSpace, Normal>{s.x, s.v, s.w, s.radius, s.mass, s.gid, list, guard, params.particle,
                                                     params.dt, params.guard_overlap});
  Kokkos::parallel_for(
      "granmix::GatherForces", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
      GatherForces<ExecSpace, Normal, WithBar>{s.x, s.v, s.w, s.radius, s.mass, s.gid, list, s.wall_history, force, torque, guard, params});
}

}  // namespace granmix
