#pragma once
//! Forces and torques of one step: the particle contacts in SIMD batches (contact_forces),
//! then each particle's sum of gravity, its contacts' shares, walls and bar (gather_forces).
#include "contact_forces.hpp"
#include "gather_forces.hpp"

namespace granmix {

template <class ExecSpace, class Normal, bool WithBar, class R = simd::PackFor<ExecSpace>>
void compute_forces(const ExecSpace& space, const ParticleStore<typename ExecSpace::memory_space>& s,
                    const NeighborList<typename ExecSpace::memory_space>& list, const VecView<typename ExecSpace::memory_space>& force,
                    const VecView<typename ExecSpace::memory_space>& torque,
                    const Kokkos::View<int*, typename ExecSpace::memory_space>& wall_slots_held,
                    const GuardViews<typename ExecSpace::memory_space>& guard, const ForceParams& params) {
  contact_forces<ExecSpace, Normal, R>(space, s.x, s.v, s.w, s.radius, s.gid, list, guard, params.particle, params.dt,
                                       params.guard_overlap);
  Kokkos::parallel_for("granmix::GatherForces", Kokkos::RangePolicy<ExecSpace>(space, 0, s.size()),
                       GatherForces<ExecSpace, Normal, WithBar>{s.x, s.v, s.w, s.radius, s.mass, s.gid, list, s.wall_history,
                                                                wall_slots_held, force, torque, guard, params});
}

}  // namespace granmix
