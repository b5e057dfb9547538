#pragma once
//! Carries tangential history from the previous neighbor list into a freshly built one,
//! matched by partner global id. Both rows are sorted by gid, so one merge pass suffices.
//! Contacts absent from the old row start with zero history; the force kernel erases the
//! history of pairs that are not touching, so stale entries never come back.
#include <granmix/neighbor_list.hpp>

namespace granmix {

template <class ExecSpace>
struct RemapHistory {
  using mem = typename ExecSpace::memory_space;
  Kokkos::View<const int*, mem> old_row;  //!< row of particle i in the old list (its old index)
  Kokkos::View<const int*, mem> old_count;
  Kokkos::View<const GlobalId**, mem> old_gid;
  Kokkos::View<const real** [3], mem> old_history;
  Kokkos::View<const int*, mem> new_count;
  Kokkos::View<const GlobalId**, mem> new_gid;
  Kokkos::View<real** [3], mem> new_history;

  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    const int o = old_row(i);
    const int no = (o >= 0 && o < static_cast<int>(old_count.extent(0))) ? old_count(o) : 0;  // first build: no old rows
    int a = 0;
    for (int k = 0; k < new_count(i); ++k) {
      const GlobalId g = new_gid(i, k);
      while (a < no && old_gid(o, a) < g) ++a;
      const bool found = a < no && old_gid(o, a) == g;
      for (int d = 0; d < 3; ++d) new_history(i, k, d) = found ? old_history(o, a, d) : 0.0;
    }
  }
};

//! old_row(i) = index in the old list of the particle now stored at i (-1: no old row).
template <class ExecSpace>
void remap_history(const ExecSpace& space, const NeighborList<typename ExecSpace::memory_space>& old_list,
                   NeighborList<typename ExecSpace::memory_space>& new_list,
                   const Kokkos::View<int*, typename ExecSpace::memory_space>& old_row, int n) {
  RemapHistory<ExecSpace> k{old_row, old_list.count, old_list.partner_gid, old_list.history,
                            new_list.count, new_list.partner_gid, new_list.history};
  Kokkos::parallel_for("granmix::RemapHistory", Kokkos::RangePolicy<ExecSpace>(space, 0, n), k);
}

}  // namespace granmix
