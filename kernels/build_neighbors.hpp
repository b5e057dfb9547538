#pragma once
//! Verlet half list in compressed rows from the cell grid: a count sweep of the 27-cell
//! stencil (partners with larger and with smaller ids), exclusive scans into row and reverse
//! row offsets, a fill sweep (rows sorted by partner global id, reverse rows by owner id, the
//! per-pair constants), and each contact's slot in its partner's reverse row by binary search.
#include <granmix/cell_list.hpp>
#include <granmix/contact_law.hpp>
#include <granmix/neighbor_list.hpp>

namespace granmix {

template <class ExecSpace>
struct BuildNeighbors {
  using mem = typename ExecSpace::memory_space;
  struct TagCount {};
  struct TagFill {};
  struct TagSlots {};

  CellGrid grid;
  VecView<mem> x;
  ScalarView<mem> radius, mass;
  GidView<mem> gid;
  Kokkos::View<int*, mem> cell_of, cell_start, particles;
  NeighborList<mem> list;
  real skin;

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
              if (gj > gi)
                upper(j);
              else
                lower(j);
            }
          }
        }
      }
    }
  }

  //! Insertion sort of entries [begin, end) by key(entry) (rows are short).
  template <class Key, class Swap>
  KOKKOS_INLINE_FUNCTION static void sort_range(const int begin, const int end, Key&& key, Swap&& swap_down) {
    for (int a = begin + 1; a < end; ++a)
      for (int b = a; b > begin && key(b - 1) > key(b); --b) swap_down(b);
  }

  //! Row lengths into row_start(i), reverse row lengths into rev_start(i) (scanned afterwards).
  KOKKOS_INLINE_FUNCTION void operator()(TagCount, const int i) const {
    int up = 0, low = 0;
    for_each_candidate(
        i, [&](int) { ++up; }, [&](int) { ++low; });
    list.row_start(i) = up;
    list.rev_start(i) = low;
  }

  //! Fills both rows of i within the offsets the scans gave.
  KOKKOS_INLINE_FUNCTION void operator()(TagFill, const int i) const {
    const int begin = list.row_start(i), rev_begin = list.rev_start(i);
    int c = begin, m = rev_begin;
    for_each_candidate(
        i,
        [&](int j) {
          list.partner(c) = j;
          list.partner_gid(c) = gid(j);
          ++c;
        },
        [&](int j) { list.rev_owner(m++) = j; });
    sort_range(
        begin, c, [&](int a) { return list.partner_gid(a); },
        [&](int b) {
          const GlobalId g = list.partner_gid(b);
          const int p = list.partner(b);
          list.partner_gid(b) = list.partner_gid(b - 1);
          list.partner(b) = list.partner(b - 1);
          list.partner_gid(b - 1) = g;
          list.partner(b - 1) = p;
        });
    for (int a = begin; a < c; ++a) {
      const int j = list.partner(a);
      list.owner(a) = i;
      list.r_eff(a) = reduced(radius(i), radius(j));
      list.m_eff(a) = reduced(mass(i), mass(j));
    }
    sort_range(
        rev_begin, m, [&](int a) { return gid(list.rev_owner(a)); },
        [&](int b) {
          const int o = list.rev_owner(b);
          list.rev_owner(b) = list.rev_owner(b - 1);
          list.rev_owner(b - 1) = o;
        });
  }

  //! Needs every row filled: finds each owner's contact with i by binary search by gid and
  //! links it to i's reverse entry.
  KOKKOS_INLINE_FUNCTION void operator()(TagSlots, const int i) const {
    const GlobalId gi = gid(i);
    int first = i, last = i;
    for (int m = list.rev_start(i); m < list.rev_start(i + 1); ++m) {
      const int o = list.rev_owner(m);
      if (o < first) first = o;
      if (o > last) last = o;
      int lo = list.row_start(o), hi = list.row_start(o + 1) - 1;
      while (lo < hi) {
        const int mid = (lo + hi) / 2;
        if (list.partner_gid(mid) < gi)
          lo = mid + 1;
        else
          hi = mid;
      }
      list.partner_slot(lo) = m;  // the pair is in the owner's row: the cutoff is symmetric
    }
    list.first_owner(i) = first;
    list.last_owner(i) = last;
  }
};

//! Exclusive scan of the first n entries of `counts` in place; entry n becomes the total.
template <class ExecSpace>
int exclusive_scan_counts(const ExecSpace& space, const Kokkos::View<int*, typename ExecSpace::memory_space>& counts,
                          int n, const char* label) {
  int total = 0;
  Kokkos::parallel_scan(
      label, Kokkos::RangePolicy<ExecSpace>(space, 0, n + 1),
      KOKKOS_LAMBDA(const int i, int& sum, const bool final) {
        const int here = i < n ? counts(i) : 0;
        if (final) counts(i) = sum;
        sum += here;
      },
      total);
  return total;
}

//! Builds `list` (rows, reverse rows, per-pair constants, padded tail) for the n binned
//! particles. The contact arrays grow to the largest count seen so far plus a margin (a high-
//! water mark), so a list that breathes from build to build is not reallocated each time;
//! history is allocated alongside but not filled (remap_history does that).
template <class ExecSpace>
void build_neighbors(const ExecSpace& space, NeighborList<typename ExecSpace::memory_space>& list,
                     const CellList<typename ExecSpace::memory_space>& cells,
                     const VecView<typename ExecSpace::memory_space>& x,
                     const ScalarView<typename ExecSpace::memory_space>& radius,
                     const ScalarView<typename ExecSpace::memory_space>& mass,
                     const GidView<typename ExecSpace::memory_space>& gid, int n) {
  using mem = typename ExecSpace::memory_space;
  using K = BuildNeighbors<ExecSpace>;
  if (static_cast<int>(list.row_start.extent(0)) < n + 1) {
    list.row_start = Kokkos::View<int*, mem>("granmix::neighbors::row_start", n + 1);
    list.rev_start = Kokkos::View<int*, mem>("granmix::neighbors::rev_start", n + 1);
    list.first_owner = Kokkos::View<int*, mem>("granmix::neighbors::first_owner", n + 1);
    list.last_owner = Kokkos::View<int*, mem>("granmix::neighbors::last_owner", n + 1);
  }
  K k{cells.grid, x, radius, mass, gid, cells.cell_of, cells.cell_start, cells.particles, list, list.skin};
  Kokkos::parallel_for("granmix::BuildNeighbors::count",
                       Kokkos::RangePolicy<ExecSpace, typename K::TagCount>(space, 0, n), k);
  const int contacts = exclusive_scan_counts(space, list.row_start, n, "granmix::BuildNeighbors::row_scan");
  exclusive_scan_counts(space, list.rev_start, n, "granmix::BuildNeighbors::rev_scan");  // the same total

  if (contacts > list.capacity || list.capacity == 0) {
    // 20 % headroom: a settling or stirred bed's contact count drifts by a few per cent.
    const int wanted = contacts + contacts / 5 + kContactAlign;
    const int cap = (wanted + kContactAlign - 1) / kContactAlign * kContactAlign;
    list.capacity = cap;
    list.owner = Kokkos::View<int*, mem>("granmix::neighbors::owner", cap);
    list.partner = Kokkos::View<int*, mem>("granmix::neighbors::partner", cap);
    list.partner_gid = Kokkos::View<GlobalId*, mem>("granmix::neighbors::partner_gid", cap);
    list.partner_slot = Kokkos::View<int*, mem>("granmix::neighbors::partner_slot", cap);
    list.r_eff = Kokkos::View<real*, mem>("granmix::neighbors::r_eff", cap);
    list.m_eff = Kokkos::View<real*, mem>("granmix::neighbors::m_eff", cap);
    list.history = Kokkos::View<real* [3], Kokkos::LayoutLeft, mem>("granmix::neighbors::history", cap);
    list.owner_result =
        Kokkos::View<real* [kPairResultWidth], Kokkos::LayoutLeft, mem>("granmix::neighbors::owner_result", cap);
    list.rev_capacity = cap + 1;  // the last slot takes the masked tail lanes' writes
    list.rev_owner = Kokkos::View<int*, mem>("granmix::neighbors::rev_owner", list.rev_capacity);
    list.received = Kokkos::View<real* [kPairResultWidth], Kokkos::LayoutRight, mem>("granmix::neighbors::received",
                                                                                     list.rev_capacity);
    k.list = list;
  }
  list.contacts = contacts;
  k.list.contacts = contacts;
  Kokkos::parallel_for("granmix::BuildNeighbors::fill",
                       Kokkos::RangePolicy<ExecSpace, typename K::TagFill>(space, 0, n), k);
  Kokkos::parallel_for("granmix::BuildNeighbors::slots",
                       Kokkos::RangePolicy<ExecSpace, typename K::TagSlots>(space, 0, n), k);

  // The tail of the last batch: harmless contacts (the last particle with itself, never
  // touching since the batch masks lanes past `contacts`) whose partner writes go to the spare
  // slot. The last particle: the in-order step's last group, which computes the tail, finishes
  // it after the tail's batch has read it.
  const int padded_end = (contacts + kContactAlign - 1) / kContactAlign * kContactAlign;
  if (padded_end > contacts) {
    const NeighborList<mem> l = list;
    const int spare = list.rev_capacity - 1, last = n > 0 ? n - 1 : 0;
    Kokkos::parallel_for(
        "granmix::BuildNeighbors::pad", Kokkos::RangePolicy<ExecSpace>(space, contacts, padded_end),
        KOKKOS_LAMBDA(const int c) {
          l.owner(c) = last;
          l.partner(c) = last;
          l.partner_gid(c) = -1;
          l.partner_slot(c) = spare;
          l.r_eff(c) = 1;
          l.m_eff(c) = 1;
          for (int d = 0; d < 3; ++d) l.history(c, d) = 0;
        });
  }
}

}  // namespace granmix
