#pragma once
//! The x-force the particles exert on the bar at the last force evaluation: minus the sum of
//! the bar candidates' x-results (wall_list.hpp), taken in increasing global id, so that the
//! sum is the same bits whatever the storage order, the backend, the thread count or where a
//! resumed run built its list (a candidate that does not touch adds -0.0, which changes no
//! sum). Both passes are serial and short (the bar's candidates, a few hundred in the paper's
//! bed): on host memory they run in place, elsewhere as one-thread kernels.
#include <granmix/particles.hpp>
#include <granmix/wall_list.hpp>

namespace granmix {

//! Insertion sort of the bar's candidates by global id (storage order is by cell, so ids come
//! shuffled; the candidates are few and the pass runs once per list build).
template <class MemSpace>
struct OrderBarCandidates {
  WallList<MemSpace> walls;
  GidView<MemSpace> gid;
  BarOrder<MemSpace> order;
  KOKKOS_INLINE_FUNCTION void operator()(const int) const {
    int k = 0;
    for (int c = 0; c < walls.contacts; ++c) {
      if (walls.slot(c) != kBarSlot) continue;
      const GlobalId g = gid(walls.particle(c));
      int j = k++;
      for (; j > 0 && gid(walls.particle(order.candidate(j - 1))) > g; --j) order.candidate(j) = order.candidate(j - 1);
      order.candidate(j) = c;
    }
    order.count() = k;
  }
};

template <class MemSpace>
struct SumBarForce {
  WallList<MemSpace> walls;
  BarOrder<MemSpace> order;
  KOKKOS_INLINE_FUNCTION void operator()(const int) const {
    real f = 0;
    for (int k = 0; k < order.count(); ++k) f = f - walls.result(order.candidate(k), 0);
    order.force_x() = f;
  }
};

template <class ExecSpace, class Functor>
void run_serial_pass(const ExecSpace& space, const char* name, const Functor& f) {
  if constexpr (Kokkos::SpaceAccessibility<Kokkos::HostSpace, typename ExecSpace::memory_space>::accessible) {
    space.fence();
    f(0);
  } else {
    Kokkos::parallel_for(name, Kokkos::RangePolicy<ExecSpace>(space, 0, 1), f);
  }
}

//! Lists the bar's candidates of `walls` by increasing gid into `order` (after a list build).
template <class ExecSpace>
void order_bar_candidates(const ExecSpace& space, const WallList<typename ExecSpace::memory_space>& walls,
                          const GidView<typename ExecSpace::memory_space>& gid,
                          BarOrder<typename ExecSpace::memory_space>& order) {
  using mem = typename ExecSpace::memory_space;
  if (!order.count.data()) {
    order.count = Kokkos::View<int, mem>("granmix::bar_order::count");
    order.force_x = Kokkos::View<real, mem>("granmix::bar_order::force_x");
  }
  if (static_cast<int>(order.candidate.extent(0)) < walls.contacts)
    order.candidate = Kokkos::View<int*, mem>("granmix::bar_order::candidate", walls.capacity);
  run_serial_pass(space, "granmix::OrderBarCandidates", OrderBarCandidates<mem>{walls, gid, order});
}

//! The x-force on the bar from the last evaluation's results (order from the same list build).
template <class ExecSpace>
real bar_force_x(const ExecSpace& space, const WallList<typename ExecSpace::memory_space>& walls,
                 const BarOrder<typename ExecSpace::memory_space>& order) {
  using mem = typename ExecSpace::memory_space;
  run_serial_pass(space, "granmix::SumBarForce", SumBarForce<mem>{walls, order});
  real f = 0;
  Kokkos::deep_copy(f, order.force_x);
  return f;
}

}  // namespace granmix
