#pragma once
//! Cell binning: count, exclusive scan, fill, then order each cell's slice by particle index.
//! The cells are numbered by flat index, or by their rank along a storage order's curve
//! (space_filling_curve.hpp) when a rank table is given: the sort bins by rank, the neighbor
//! search by flat index.
#include <granmix/cell_list.hpp>

namespace granmix {

template <class ExecSpace>
struct BinParticles {
  using mem = typename ExecSpace::memory_space;
  struct TagAssign {};
  struct TagFill {};
  struct TagOrder {};

  CellGrid grid;
  VecView<mem> x;
  Kokkos::View<int*, mem> cell_of, cell_count, cell_start, cursor, particles;
  Kokkos::View<const int*, mem> rank;  //!< position of each flat cell along the order; empty: flat

  KOKKOS_INLINE_FUNCTION void operator()(TagAssign, const int i) const {
    int cx, cy, cz;
    grid.cell_of(load(x, i), cx, cy, cz);
    const int flat = grid.flat(cx, cy, cz);
    const int c = rank.extent(0) > 0 ? rank(flat) : flat;
    cell_of(i) = c;
    Kokkos::atomic_fetch_add(&cell_count(c), 1);  // integer: exact in any order
  }
  KOKKOS_INLINE_FUNCTION void operator()(TagFill, const int i) const {
    const int slot = Kokkos::atomic_fetch_add(&cursor(cell_of(i)), 1);
    particles(slot) = i;
  }
  //! Insertion sort of one cell's slice: the slot order from the atomic fill depends on
  //! thread timing, the sorted order does not.
  KOKKOS_INLINE_FUNCTION void operator()(TagOrder, const int c) const {
    const int begin = cell_start(c), end = cell_start(c + 1);
    for (int a = begin + 1; a < end; ++a) {
      const int key = particles(a);
      int b = a - 1;
      while (b >= begin && particles(b) > key) {
        particles(b + 1) = particles(b);
        --b;
      }
      particles(b + 1) = key;
    }
  }
};

//! Bins the first n particles of x into `cells` on the given grid, the cells numbered by `rank`
//! (a permutation of the flat indices) when it is not empty.
template <class ExecSpace>
void bin_particles(const ExecSpace& space, CellList<typename ExecSpace::memory_space>& cells, const CellGrid& grid,
                   const VecView<typename ExecSpace::memory_space>& x, int n,
                   const Kokkos::View<const int*, typename ExecSpace::memory_space>& rank = {}) {
  using mem = typename ExecSpace::memory_space;
  using K = BinParticles<ExecSpace>;
  cells.grid = grid;
  const int nc = grid.num_cells();
  if (static_cast<int>(cells.cell_of.extent(0)) < n)
    cells.cell_of = Kokkos::View<int*, mem>("granmix::cells::cell_of", n);
  if (static_cast<int>(cells.particles.extent(0)) < n)
    cells.particles = Kokkos::View<int*, mem>("granmix::cells::particles", n);
  if (static_cast<int>(cells.cell_start.extent(0)) < nc + 1) {
    cells.cell_start = Kokkos::View<int*, mem>("granmix::cells::cell_start", nc + 1);
    cells.cell_count = Kokkos::View<int*, mem>("granmix::cells::cell_count", nc + 1);
  }
  Kokkos::deep_copy(space, cells.cell_count, 0);

  K k{grid, x, cells.cell_of, cells.cell_count, cells.cell_start, cells.cell_count, cells.particles, rank};
  Kokkos::parallel_for("granmix::BinParticles::assign",
                       Kokkos::RangePolicy<ExecSpace, typename K::TagAssign>(space, 0, n), k);

  auto count = cells.cell_count;
  auto start = cells.cell_start;
  Kokkos::parallel_scan(
      "granmix::BinParticles::scan", Kokkos::RangePolicy<ExecSpace>(space, 0, nc + 1),
      KOKKOS_LAMBDA(const int c, int& sum, const bool final) {
        const int here = c < nc ? count(c) : 0;
        if (final) {
          start(c) = sum;
          count(c) = sum;  // becomes the fill cursor
        }
        sum += here;
      });
  Kokkos::parallel_for("granmix::BinParticles::fill", Kokkos::RangePolicy<ExecSpace, typename K::TagFill>(space, 0, n),
                       k);
  Kokkos::parallel_for("granmix::BinParticles::order",
                       Kokkos::RangePolicy<ExecSpace, typename K::TagOrder>(space, 0, nc), k);
}

}  // namespace granmix
