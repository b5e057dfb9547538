#pragma once
//! Largest overlap over reduced radius (h / r_ij for pairs, h / r_i for walls and the bar).
#include <granmix/force_params.hpp>
#include <granmix/neighbor_list.hpp>
#include <granmix/particles.hpp>

namespace granmix {

template <class ExecSpace>
struct MaxOverlap {
  using mem = typename ExecSpace::memory_space;
  VecView<mem> x;
  ScalarView<mem> radius;
  Kokkos::View<int*, mem> row_start, partner;
  PlaneWalls planes;
  bool with_bar;
  BarState bar;

  KOKKOS_INLINE_FUNCTION void operator()(const int i, real& worst) const {
    const Vec3 xi = load(x, i);
    const real ri = radius(i);
    for (int k = row_start(i); k < row_start(i + 1); ++k) {
      const int j = partner(k);
      const real rj = radius(j);
      const real h = ri + rj - Kokkos::Experimental::sqrt(norm2(xi - load(x, j)));
      if (h > 0 && h / reduced(ri, rj) > worst) worst = h / reduced(ri, rj);
    }
    for (int s = 0; s < kPlaneSlots; ++s) {
      if (!planes.active[s]) continue;
      const real h = ri - planes.distance(s, xi);
      if (h > 0 && h / ri > worst) worst = h / ri;
    }
    if (with_bar) {
      const real h = ri - bar.closest(xi).distance;
      if (h > 0 && h / ri > worst) worst = h / ri;
    }
  }
};

template <class ExecSpace>
real max_overlap_ratio(const ExecSpace& space, const ParticleStore<typename ExecSpace::memory_space>& s,
                       const NeighborList<typename ExecSpace::memory_space>& list, const PlaneWalls& planes,
                       bool with_bar, const BarState& bar) {
  real worst = 0;
  Kokkos::parallel_reduce("granmix::MaxOverlap", Kokkos::RangePolicy<ExecSpace>(space, 0, s.size()),
                          MaxOverlap<ExecSpace>{s.x, s.radius, list.row_start, list.partner, planes, with_bar, bar},
                          Kokkos::Max<real>(worst));
  return worst;
}

}  // namespace granmix
