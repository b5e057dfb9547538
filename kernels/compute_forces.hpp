#pragma once
//! Forces and torques of one step: each particle's own contacts (its half row, walls, bar)
//! and gravity (owned_forces), then the contacts it receives from smaller ids (gather_forces).
#include "gather_forces.hpp"
#include "owned_forces.hpp"

namespace granmix {

template <class ExecSpace, class Normal, bool WithBar>
void compute_forces(const ExecSpace& space, const ParticleStore<typename ExecSpace::memory_space>& s,
                    const NeighborList<typename ExecSpace::memory_space>& list, const VecView<typename ExecSpace::memory_space>& force,
                    const VecView<typename ExecSpace::memory_space>& torque,
                    const GuardViews<typename ExecSpace::memory_space>& guard, const ForceParams& params) {
  const int n = s.size();
  Kokkos::parallel_for("granmix::OwnedForces", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
                       OwnedForces<ExecSpace, Normal, WithBar>{s.x, s.v, s.w, s.radius, s.mass, s.gid, list, s.wall_history,
                                                               force, torque, guard, params});
  Kokkos::parallel_for("granmix::GatherForces", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
                       GatherForces<ExecSpace>{list, force, torque});
}

}  // namespace granmix
