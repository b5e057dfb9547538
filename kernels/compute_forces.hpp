#pragma once
//! Forces and torques of one step: the particle contacts and the wall and bar contacts in SIMD
//! batches, in one launch (contact_forces.hpp, wall_contacts.hpp), then each particle's sum of
//! gravity and its contacts' shares (gather_forces.hpp). The step loop runs the gather inside
//! the Gear corrector (gear_correct.hpp, with force_gather() as its force source), so a step is
//! two launches; compute_forces() runs both passes into force and torque Views (the priming
//! step, tests and benchmarks).
#include <kernels/contact_forces.hpp>
#include <kernels/gather_forces.hpp>
#include <kernels/wall_contacts.hpp>

namespace granmix {

//! One range over the particle contacts' batches, then the wall candidates' batches.
template <class Pairs, class Walls>
struct PairAndWallBatches {
  Pairs pairs;
  Walls walls;
  int pair_batches;
  KOKKOS_INLINE_FUNCTION void operator()(const int b) const {
    if (b < pair_batches)
      pairs(b);
    else
      walls(b - pair_batches);
  }
};

//! The contact batches of one step: particle pairs, then wall candidates.
template <class ExecSpace, class Normal, class R = simd::PackFor<ExecSpace>>
PairAndWallBatches<ContactForces<ExecSpace, Normal, R>, WallContacts<ExecSpace, Normal, R>> contact_batches(
    const ParticleStore<typename ExecSpace::memory_space>& s,
    const NeighborList<typename ExecSpace::memory_space>& list, const WallList<typename ExecSpace::memory_space>& walls,
    const DeviceGuard<typename ExecSpace::memory_space>& guard, const ForceParams& params) {
  using Pairs = ContactForces<ExecSpace, Normal, R>;
  using Walls = WallContacts<ExecSpace, Normal, R>;
  static_assert(kContactAlign % Pairs::W == 0, "contact arrays are padded to a multiple of the pack width");
  return {Pairs{s.x, s.v, s.w, s.radius, s.gid, list, guard, params.particle, params.dt},
          Walls{s.x, s.v, s.w, s.radius, s.mass, s.gid, s.wall_history, walls, guard, params},
          Pairs::batches(list.contacts)};
}

template <class ExecSpace, class Normal, class R = simd::PackFor<ExecSpace>>
void all_contacts(const ExecSpace& space, const ParticleStore<typename ExecSpace::memory_space>& s,
                  const NeighborList<typename ExecSpace::memory_space>& list,
                  const WallList<typename ExecSpace::memory_space>& walls,
                  const DeviceGuard<typename ExecSpace::memory_space>& guard, const ForceParams& params) {
  const auto batches = contact_batches<ExecSpace, Normal, R>(s, list, walls, guard, params);
  const int wall_batches = decltype(batches.walls)::batches(walls.contacts);
  if (batches.pair_batches + wall_batches == 0) return;
  Kokkos::parallel_for("granmix::Contacts",
                       Kokkos::RangePolicy<ExecSpace>(space, 0, batches.pair_batches + wall_batches), batches);
}

//! The gather as a functor (force and torque are where its own pass stores; the fused corrector
//! leaves them untouched).
template <class ExecSpace>
GatherForces<ExecSpace> force_gather(const ParticleStore<typename ExecSpace::memory_space>& s,
                                     const NeighborList<typename ExecSpace::memory_space>& list,
                                     const WallList<typename ExecSpace::memory_space>& walls,
                                     const VecView<typename ExecSpace::memory_space>& force,
                                     const VecView<typename ExecSpace::memory_space>& torque,
                                     const ForceParams& params) {
  return {s.mass, list, walls, force, torque, params.gravity};
}

template <class ExecSpace, class Normal, class R = simd::PackFor<ExecSpace>>
void compute_forces(const ExecSpace& space, const ParticleStore<typename ExecSpace::memory_space>& s,
                    const NeighborList<typename ExecSpace::memory_space>& list,
                    const WallList<typename ExecSpace::memory_space>& walls,
                    const VecView<typename ExecSpace::memory_space>& force,
                    const VecView<typename ExecSpace::memory_space>& torque,
                    const DeviceGuard<typename ExecSpace::memory_space>& guard, const ForceParams& params) {
  all_contacts<ExecSpace, Normal, R>(space, s, list, walls, guard, params);
  Kokkos::parallel_for("granmix::GatherForces", Kokkos::RangePolicy<ExecSpace>(space, 0, s.size()),
                       force_gather<ExecSpace>(s, list, walls, force, torque, params));
}

}  // namespace granmix
