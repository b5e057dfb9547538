#pragma once
//! Verlet half list from the cell grid (count pass, capacity check, fill pass, rows sorted by
//! partner global id) and its reverse index (found in the same stencil sweeps: partners with
//! smaller ids, then each entry's slot in its owner's row by binary search).
#include <granmix/cell_list.hpp>
#include <granmix/contact_law.hpp>
#include <granmix/neighbor_list.hpp>

namespace granmix {

template <class ExecSpace>
struct BuildNeighbors {
  using mem = typename ExecSpace::memory_space;
  struct TagCount {};
  struct TagMaxReverse {};
  struct TagFill {};
  struct TagSlots {};

  CellGrid grid;
  VecView<mem> x;
  ScalarView<mem> radius;
  GidView<mem> gid;
  Kokkos::View<int*, mem> cell_of, cell_start, particles;
  Kokkos::View<int*, mem> count;
  Kokkos::View<int**, mem> partner;
  Kokkos::View<GlobalId**, mem> partner_gid;
  Kokkos::View<int**, mem> partner_slot;
  ScalarView<mem> mass;
  Kokkos::View<real** [2], mem> pair_reduced;
  Kokkos::View<int*, mem> rev_count;
  Kokkos::View<int**, mem> rev_owner;
  real skin;
  int capacity, rev_capacity;

  //! Calls upper(j) for every j within the cutoff of i with gid(j) above i's, lower(j) for
  //! those below: one sweep of the 27-cell stencil serves the row and the reverse row.
  template <class Upper, class Lower>
  KOKKOS_INLINE_FUNCTION void for_each_candidate(const int i, Upper&& upper, Lower&& lower) const {
    const Vec3 xi = load(x, i);
    const real ri = radius(i);
    const GlobalId gi = gid(i);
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
            const GlobalId gj = gid(j);
            if (gj == gi) continue;
            const real cut = ri + radius(j) + skin;
            if (norm2(xi - load(x, j)) < cut * cut) {
              if (gj > gi) upper(j);
              else lower(j);
            }
          }
        }
      }
    }
  }

  //! Insertion sort of the first n entries of a row by key(entry) (rows are short).
  template <class Key, class Swap>
  KOKKOS_INLINE_FUNCTION static void sort_row(const int n, Key&& key, Swap&& move_down) {
    for (int a = 1; a < n; ++a)
      for (int b = a; b > 0 && key(b - 1) > key(b); --b) move_down(b);
  }

  KOKKOS_INLINE_FUNCTION void operator()(TagCount, const int i, int& max_count) const {
    int up = 0, low = 0;
    for_each_candidate(i, [&](int) { ++up; }, [&](int) { ++low; });
    count(i) = up;
    rev_count(i) = low;
    if (up > max_count) max_count = up;
  }
  KOKKOS_INLINE_FUNCTION void operator()(TagMaxReverse, const int i, int& max_count) const {
    if (rev_count(i) > max_count) max_count = rev_count(i);
  }

  //! Fills both rows of i (the counts are known: the fill stays within the capacities).
  KOKKOS_INLINE_FUNCTION void operator()(TagFill, const int i) const {
    int n = 0, low = 0;
    for_each_candidate(
        i,
        [&](int j) {
          if (n < capacity) {
            partner(i, n) = j;
            partner_gid(i, n) = gid(j);
          }
          ++n;
        },
        [&](int j) {
          if (low < rev_capacity) rev_owner(i, low) = j;
          ++low;
        });
    sort_row(
        n, [&](int a) { return partner_gid(i, a); },
        [&](int b) {
          const GlobalId g = partner_gid(i, b);
          const int p = partner(i, b);
          partner_gid(i, b) = partner_gid(i, b - 1);
          partner(i, b) = partner(i, b - 1);
          partner_gid(i, b - 1) = g;
          partner(i, b - 1) = p;
        });
    for (int a = 0; a < n; ++a) {
      const int j = partner(i, a);
      pair_reduced(i, a, 0) = reduced(radius(i), radius(j));
      pair_reduced(i, a, 1) = reduced(mass(i), mass(j));
    }
    sort_row(
        low, [&](int a) { return gid(rev_owner(i, a)); },
        [&](int b) {
          const int o = rev_owner(i, b);
          rev_owner(i, b) = rev_owner(i, b - 1);
          rev_owner(i, b - 1) = o;
        });
  }

  //! Needs every row filled: finds each owner's slot for i by binary search by gid and links
  //! it to i's reverse entry.
  KOKKOS_INLINE_FUNCTION void operator()(TagSlots, const int i) const {
    const GlobalId gi = gid(i);
    for (int m = 0; m < rev_count(i); ++m) {
      const int o = rev_owner(i, m);
      int lo = 0, hi = count(o) - 1;
      while (lo < hi) {
        const int mid = (lo + hi) / 2;
        if (partner_gid(o, mid) < gi) lo = mid + 1;
        else hi = mid;
      }
      partner_slot(o, lo) = m;  // the pair is in the owner's row: the cutoff is symmetric
    }
  }
};

//! Builds `list` (half rows, reverse rows, per-contact result arrays) for the n binned
//! particles. Rows grow to the largest count seen so far (high-water mark), so the fills
//! never overflow; history is allocated alongside but not filled (remap_history does that).
template <class ExecSpace>
void build_neighbors(const ExecSpace& space, NeighborList<typename ExecSpace::memory_space>& list,
                     const CellList<typename ExecSpace::memory_space>& cells, const VecView<typename ExecSpace::memory_space>& x,
                     const ScalarView<typename ExecSpace::memory_space>& radius,
                     const ScalarView<typename ExecSpace::memory_space>& mass,
                     const GidView<typename ExecSpace::memory_space>& gid, int n) {
  using mem = typename ExecSpace::memory_space;
  using K = BuildNeighbors<ExecSpace>;
  if (static_cast<int>(list.count.extent(0)) < n) {
    list.count = Kokkos::View<int*, mem>("granmix::neighbors::count", n);
    list.rev_count = Kokkos::View<int*, mem>("granmix::neighbors::rev_count", n);
  }
  K k{cells.grid, x, radius, gid, cells.cell_of, cells.cell_start, cells.particles, list.count, list.partner,
      list.partner_gid, list.partner_slot, mass, list.pair_reduced, list.rev_count, list.rev_owner, list.skin, list.capacity, list.rev_capacity};
  int max_upper = 0, max_lower = 0;
  Kokkos::parallel_reduce("granmix::BuildNeighbors::count", Kokkos::RangePolicy<ExecSpace, typename K::TagCount>(space, 0, n), k,
                          Kokkos::Max<int>(max_upper));
  Kokkos::parallel_reduce("granmix::BuildNeighbors::max_reverse",
                          Kokkos::RangePolicy<ExecSpace, typename K::TagMaxReverse>(space, 0, n), k, Kokkos::Max<int>(max_lower));
  const bool grow_rows = static_cast<int>(list.partner.extent(0)) < n;
  if (max_upper > list.capacity || grow_rows) {
    const int cap = max_upper > list.capacity ? max_upper : list.capacity;
    const int alloc = cap > 0 ? cap : 1;
    list.capacity = cap;
    list.partner = Kokkos::View<int**, mem>("granmix::neighbors::partner", n, alloc);
    list.partner_gid = Kokkos::View<GlobalId**, mem>("granmix::neighbors::partner_gid", n, alloc);
    list.partner_slot = Kokkos::View<int**, mem>("granmix::neighbors::partner_slot", n, alloc);
    list.history = Kokkos::View<real** [3], mem>("granmix::neighbors::history", n, alloc);
    list.pair_reduced = Kokkos::View<real** [2], mem>("granmix::neighbors::pair_reduced", n, alloc);
    k.partner = list.partner;
    k.pair_reduced = list.pair_reduced;
    k.partner_gid = list.partner_gid;
    k.partner_slot = list.partner_slot;
    k.capacity = cap;
  }
  if (max_lower > list.rev_capacity || grow_rows) {
    const int cap = max_lower > list.rev_capacity ? max_lower : list.rev_capacity;
    list.rev_capacity = cap;
    list.rev_owner = Kokkos::View<int**, mem>("granmix::neighbors::rev_owner", n, cap > 0 ? cap : 1);
    list.received = Kokkos::View<real** [kPairResultWidth], mem>("granmix::neighbors::received", n, cap > 0 ? cap : 1);
    k.rev_owner = list.rev_owner;
    k.rev_capacity = cap;
  }
  Kokkos::parallel_for("granmix::BuildNeighbors::fill", Kokkos::RangePolicy<ExecSpace, typename K::TagFill>(space, 0, n), k);
  Kokkos::parallel_for("granmix::BuildNeighbors::slots", Kokkos::RangePolicy<ExecSpace, typename K::TagSlots>(space, 0, n), k);
}

}  // namespace granmix
