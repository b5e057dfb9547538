#pragma once
//! Completes each particle's force and torque after owned_forces: adds the contacts in which
//! the particle is the partner (its reverse row, owners in increasing global id), read from
//! the owners' slots (the force on the owner, negated here, and the torque on this particle).
//! One thread per particle writes only that particle's force and torque: no atomics, bitwise
//! independent of the backend and the thread count.
#include <granmix/neighbor_list.hpp>
#include <granmix/types.hpp>

namespace granmix {

template <class ExecSpace>
struct GatherForces {
  using mem = typename ExecSpace::memory_space;
  NeighborList<mem> list;
  VecView<mem> force, torque;

  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    const int m_end = list.rev_count(i);
    if (m_end == 0) return;
    Vec3 f = load(force, i), t = load(torque, i);
    for (int m = 0; m < m_end; ++m) {
      const int o = list.rev_owner(i, m), s = list.rev_slot(i, m);
      const auto& r = list.pair_result;
      f = f - Vec3{r(o, s, 0), r(o, s, 1), r(o, s, 2)};
      t = t + Vec3{r(o, s, 3), r(o, s, 4), r(o, s, 5)};
    }
    store(force, i, f);
    store(torque, i, t);
  }
};

}  // namespace granmix
