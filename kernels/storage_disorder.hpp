#pragma once
//! How far the storage has drifted from its order: the number of consecutive stored particles
//! whose cells (as binned: flat index or rank along the curve) go backwards. Zero right after a
//! sort; it grows as particles change cells, and the engine re-sorts when it passes the
//! configured fraction of the particles (EngineConfig::resort_disorder). An integer sum: exact in
//! any order.
#include <Kokkos_Core.hpp>

namespace granmix {

template <class ExecSpace>
int storage_disorder(const ExecSpace& space, const Kokkos::View<int*, typename ExecSpace::memory_space>& cell_of,
                     int n) {
  int breaks = 0;
  if (n < 2) return 0;
  Kokkos::parallel_reduce(
      "granmix::StorageDisorder", Kokkos::RangePolicy<ExecSpace>(space, 1, n),
      KOKKOS_LAMBDA(const int i, int& sum) { sum += cell_of(i) < cell_of(i - 1) ? 1 : 0; }, breaks);
  return breaks;
}

}  // namespace granmix
