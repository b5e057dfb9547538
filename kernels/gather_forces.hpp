#pragma once
//! Completes each particle's force and torque after owned_forces: adds the contacts in which
//! the particle is the partner (its reverse row, owners in increasing global id), as the
//! owners left them in its row of list.received (the force on the owner, negated here, and
//! the torque on this particle).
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
    const auto& r = list.received;
    for (int m = 0; m < m_end; ++m) {
      f = f - Vec3{r(i, m, 0), r(i, m, 1), r(i, m, 2)};
      t = t + Vec3{r(i, m, 3), r(i, m, 4), r(i, m, 5)};
    }
    store(force, i, f);
    store(torque, i, t);
  }
};

}  // namespace granmix
