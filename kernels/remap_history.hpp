#pragma once
//! Carries tangential history from the previous neighbor list into a freshly built one,
//! matched by partner global id. Both rows are sorted by gid, so one merge pass suffices.
//! Contacts absent from the old row start with zero history; the force kernel erases the
//! history of pairs that are not touching, so stale entries never come back.
#include <granmix/neighbor_list.hpp>

namespace granmix {

//! Copies the current rows of `list` (n particles) into `carry`, growing it as needed.
template <class ExecSpace>
void keep_history(const ExecSpace& space, const NeighborList<typename ExecSpace::memory_space>& list,
                  HistoryCarry<typename ExecSpace::memory_space>& carry, int n) {
  using mem = typename ExecSpace::memory_space;
  carry.rows = list.capacity > 0 ? n : 0;
  if (carry.rows == 0) return;
  if (static_cast<int>(carry.row_start.extent(0)) < n + 1)
    carry.row_start = Kokkos::View<int*, mem>("granmix::carry::row_start", n + 1);
  if (carry.partner_gid.extent(0) < list.partner_gid.extent(0)) {
    carry.partner_gid = Kokkos::View<GlobalId*, mem>("granmix::carry::partner_gid", list.partner_gid.extent(0));
    carry.history =
        Kokkos::View<real* [3], Kokkos::LayoutLeft, mem>("granmix::carry::history", list.partner_gid.extent(0));
  }
  const auto from = list;
  const auto to = carry;
  const int contacts = list.contacts;
  Kokkos::parallel_for(
      "granmix::KeepHistory::rows", Kokkos::RangePolicy<ExecSpace>(space, 0, n + 1),
      KOKKOS_LAMBDA(const int i) { to.row_start(i) = from.row_start(i); });
  Kokkos::parallel_for(
      "granmix::KeepHistory::contacts", Kokkos::RangePolicy<ExecSpace>(space, 0, contacts), KOKKOS_LAMBDA(const int c) {
        to.partner_gid(c) = from.partner_gid(c);
        for (int d = 0; d < 3; ++d) to.history(c, d) = from.history(c, d);
      });
}

template <class ExecSpace>
struct RemapHistory {
  using mem = typename ExecSpace::memory_space;
  Kokkos::View<const int*, mem> old_row;  //!< row of particle i in the old list (its old index)
  HistoryCarry<mem> old_list;
  Kokkos::View<const int*, mem> new_start;
  Kokkos::View<const GlobalId*, mem> new_gid;
  Kokkos::View<real* [3], Kokkos::LayoutLeft, mem> new_history;

  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    const int o = old_row(i);
    const bool has_old = o >= 0 && o < old_list.rows;  // first build: no old rows
    int a = has_old ? old_list.row_start(o) : 0;
    const int a_end = has_old ? old_list.row_start(o + 1) : 0;
    for (int k = new_start(i); k < new_start(i + 1); ++k) {
      const GlobalId g = new_gid(k);
      while (a < a_end && old_list.partner_gid(a) < g) ++a;
      const bool found = a < a_end && old_list.partner_gid(a) == g;
      for (int d = 0; d < 3; ++d) new_history(k, d) = found ? old_list.history(a, d) : 0.0;
    }
  }
};

//! old_row(i) = index in the old list of the particle now stored at i (-1: no old row).
template <class ExecSpace>
void remap_history(const ExecSpace& space, const HistoryCarry<typename ExecSpace::memory_space>& old_list,
                   NeighborList<typename ExecSpace::memory_space>& new_list,
                   const Kokkos::View<int*, typename ExecSpace::memory_space>& old_row, int n) {
  RemapHistory<ExecSpace> k{old_row, old_list, new_list.row_start, new_list.partner_gid, new_list.history};
  Kokkos::parallel_for("granmix::RemapHistory", Kokkos::RangePolicy<ExecSpace>(space, 0, n), k);
}

}  // namespace granmix
