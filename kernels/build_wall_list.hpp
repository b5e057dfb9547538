#pragma once
//! Builds the wall candidates (wall_list.hpp) at a neighbor build: a count per particle, an
//! exclusive scan into row offsets, a fill in slot order, and a padded tail. Histories are
//! left alone: the contact kernel clears a candidate's on separation, and a slot that is no
//! candidate has none (it separated while it was one). Clearing here would lose the history
//! of a list built for a bar elsewhere than where the next forces see it (an engine made from
//! a checkpoint before its clock is set), which the rebuild trigger then replaces.
#include <granmix/wall_list.hpp>

#include <kernels/build_neighbors.hpp>  // exclusive_scan_counts

namespace granmix {

template <class ExecSpace>
void build_wall_list(const ExecSpace& space, WallList<typename ExecSpace::memory_space>& list,
                     const VecView<typename ExecSpace::memory_space>& x,
                     const ScalarView<typename ExecSpace::memory_space>& radius, const PlaneWalls& planes,
                     const BarState& bar, const bool with_bar, const real skin, const int n) {
  using mem = typename ExecSpace::memory_space;
  if (static_cast<int>(list.row_start.extent(0)) < n + 1)
    list.row_start = Kokkos::View<int*, mem>("granmix::walls::row_start", n + 1);
  const auto start = list.row_start;
  Kokkos::parallel_for(
      "granmix::BuildWallList::count", Kokkos::RangePolicy<ExecSpace>(space, 0, n), KOKKOS_LAMBDA(const int i) {
        const Vec3 xi = load(x, i);
        const real ri = radius(i);
        int count = 0;
        for (int s = 0; s < kWallSlots; ++s) count += wall_candidate(planes, bar, with_bar, s, xi, ri, skin);
        start(i) = count;
      });
  const int contacts = exclusive_scan_counts(space, list.row_start, n, "granmix::BuildWallList::scan");
  if (contacts > list.capacity || list.capacity == 0) {
    const int wanted = contacts + contacts / 5 + kContactAlign;  // headroom as the particle list
    const int cap = (wanted + kContactAlign - 1) / kContactAlign * kContactAlign;
    list.capacity = cap;
    list.particle = Kokkos::View<int*, mem>("granmix::walls::particle", cap);
    list.slot = Kokkos::View<int*, mem>("granmix::walls::slot", cap);
    list.result = Kokkos::View<real* [6], Kokkos::LayoutLeft, mem>("granmix::walls::result", cap);
  }
  list.contacts = contacts;
  list.bar_lo_at_build = bar.lo;
  const auto particle = list.particle, slot = list.slot;
  Kokkos::parallel_for(
      "granmix::BuildWallList::fill", Kokkos::RangePolicy<ExecSpace>(space, 0, n), KOKKOS_LAMBDA(const int i) {
        const Vec3 xi = load(x, i);
        const real ri = radius(i);
        int c = start(i);
        for (int s = 0; s < kWallSlots; ++s) {
          if (wall_candidate(planes, bar, with_bar, s, xi, ri, skin)) {
            particle(c) = i;
            slot(c) = s;
            ++c;
          }
        }
      });
  // The tail of the last batch: the last particle, slot 0, masked off by the kernel (lanes past
  // `contacts` neither touch nor store); the last particle, as the neighbor list's tail.
  const int padded_end = (contacts + kContactAlign - 1) / kContactAlign * kContactAlign;
  if (padded_end > contacts) {
    const int last = n > 0 ? n - 1 : 0;
    Kokkos::parallel_for(
        "granmix::BuildWallList::pad", Kokkos::RangePolicy<ExecSpace>(space, contacts, padded_end),
        KOKKOS_LAMBDA(const int c) {
          particle(c) = last;
          slot(c) = 0;
        });
  }
}

}  // namespace granmix
