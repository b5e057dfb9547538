#pragma once
//! Verlet list from the cell grid: count pass, capacity check, fill pass; each row sorted by
//! partner global id (deterministic summation order, independent of storage and build time).
#include <granmix/cell_list.hpp>
#include <granmix/neighbor_list.hpp>

namespace granmix {

template <class ExecSpace>
struct BuildNeighbors {
  using mem = typename ExecSpace::memory_space;
  struct TagCount {};
  struct TagFill {};

  CellGrid grid;
  VecView<mem> x;
  ScalarView<mem> radius;
  GidView<mem> gid;
  Kokkos::View<int*, mem> cell_of, cell_start, particles;
  Kokkos::View<int*, mem> count;
  Kokkos::View<int**, mem> partner;
  Kokkos::View<GlobalId**, mem> partner_gid;
  real skin;
  int capacity;

  template <class Visit>
  KOKKOS_INLINE_FUNCTION void for_each_candidate(const int i, Visit&& visit) const {
    const Vec3 xi = load(x, i);
    const real ri = radius(i);
    const int c = cell_of(i);
    const int cx = c % grid.nx, cy = (c / grid.nx) % grid.ny, cz = c / (grid.nx * grid.ny);
    for (int dz = -1; dz <= 1; ++dz) {
      const int z = cz + dz;
      if (z < 0 || z >= grid.nz) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        const int y = cy + dy;
        if (y < 0 || y >= grid.ny) continue;
        for (int dx = -1; dx <= 1; ++dx) {
          const int xx = cx + dx;
          if (xx < 0 || xx >= grid.nx) continue;
          const int cell = grid.flat(xx, y, z);
          for (int s = cell_start(cell); s < cell_start(cell + 1); ++s) {
            const int j = particles(s);
            if (j == i) continue;
            const real cut = ri + radius(j) + skin;
            if (norm2(xi - load(x, j)) < cut * cut) visit(j);
          }
        }
      }
    }
  }

  KOKKOS_INLINE_FUNCTION void operator()(TagCount, const int i, int& max_count) const {
    int n = 0;
    for_each_candidate(i, [&](int) { ++n; });
    count(i) = n;
    if (n > max_count) max_count = n;
  }

  KOKKOS_INLINE_FUNCTION void operator()(TagFill, const int i) const {
    int n = 0;
    for_each_candidate(i, [&](int j) {
      if (n < capacity) {
        partner(i, n) = j;
        partner_gid(i, n) = gid(j);
      }
      ++n;
    });
    // Insertion sort by partner gid (rows are short).
    for (int a = 1; a < n; ++a) {
      const GlobalId key = partner_gid(i, a);
      const int pj = partner(i, a);
      int b = a - 1;
      while (b >= 0 && partner_gid(i, b) > key) {
        partner_gid(i, b + 1) = partner_gid(i, b);
        partner(i, b + 1) = partner(i, b);
        --b;
      }
      partner_gid(i, b + 1) = key;
      partner(i, b + 1) = pj;
    }
  }
};

//! Builds `list` for the n binned particles. Rows grow to the largest count seen so far
//! (high-water mark), so the fill never overflows; history is allocated alongside but not
//! filled (remap_history does that).
template <class ExecSpace>
void build_neighbors(const ExecSpace& space, NeighborList<typename ExecSpace::memory_space>& list,
                     const CellList<typename ExecSpace::memory_space>& cells, const VecView<typename ExecSpace::memory_space>& x,
                     const ScalarView<typename ExecSpace::memory_space>& radius,
                     const GidView<typename ExecSpace::memory_space>& gid, int n) {
  using mem = typename ExecSpace::memory_space;
  using K = BuildNeighbors<ExecSpace>;
  if (static_cast<int>(list.count.extent(0)) < n) list.count = Kokkos::View<int*, mem>("granmix::neighbors::count", n);

  K k{cells.grid, x, radius, gid, cells.cell_of, cells.cell_start, cells.particles, list.count, list.partner, list.partner_gid,
      list.skin, list.capacity};
  int max_count = 0;
  Kokkos::parallel_reduce("granmix::BuildNeighbors::count", Kokkos::RangePolicy<ExecSpace, typename K::TagCount>(space, 0, n), k,
                          Kokkos::Max<int>(max_count));
  const int rows = static_cast<int>(list.partner.extent(0));
  if (max_count > list.capacity || rows < n) {
    const int cap = max_count > list.capacity ? max_count : list.capacity;
    list.capacity = cap;
    list.partner = Kokkos::View<int**, mem>("granmix::neighbors::partner", n, cap > 0 ? cap : 1);
    list.partner_gid = Kokkos::View<GlobalId**, mem>("granmix::neighbors::partner_gid", n, cap > 0 ? cap : 1);
    list.history = Kokkos::View<real** [3], mem>("granmix::neighbors::history", n, cap > 0 ? cap : 1);
    k.partner = list.partner;
    k.partner_gid = list.partner_gid;
    k.capacity = cap;
  }
  Kokkos::parallel_for("granmix::BuildNeighbors::fill", Kokkos::RangePolicy<ExecSpace, typename K::TagFill>(space, 0, n), k);
}

}  // namespace granmix
