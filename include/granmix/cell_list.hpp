#pragma once
//! Uniform cell grid for binning: cells of edge >= the pair search cutoff, particles sorted
//! by cell (count, exclusive scan, fill, then each cell's slice ordered by particle index so
//! that the result does not depend on thread timing).
#include <granmix/float_index.hpp>
#include <granmix/types.hpp>

namespace granmix {

//! Grid geometry, a plain value usable in kernels.
struct CellGrid {
  Vec3 origin{0, 0, 0};
  real inv_edge = 1;
  int nx = 1, ny = 1, nz = 1;

  //! Grid over [lo, hi] with cubic cells of edge at least min_edge and at most max_cells cells
  //! in all. The cap is on the total, not per axis: a long bed (the benchmark's replicas side by
  //! side along z) keeps cells of the cutoff's size, where a per-axis cap would widen the cells
  //! of every axis with the longest one and the 27-cell stencil would scan ever more candidates
  //! per particle. Only a domain far larger than its particles (max_cells, which the engine sets
  //! from the particle count, bounds the cell arrays' memory) gets larger cells.
  static CellGrid covering(const Vec3& lo, const Vec3& hi, real min_edge, std::int64_t max_cells = kDefaultMaxCells) {
    CellGrid g;
    g.origin = lo;
    const Vec3 span = hi - lo;
    real edge = min_edge;
    const auto fit = [&]() {
      auto cells = [&](real len) { return clamped_count(len / edge, 1, kMaxCellsPerAxis); };
      g.nx = cells(span.x);
      g.ny = cells(span.y);
      g.nz = cells(span.z);
      return static_cast<std::int64_t>(g.nx) * g.ny * g.nz;
    };
    // Each pass widens the cells by the cube root of the excess (and a little more, so that the
    // rounding down of the counts cannot stall it); a few passes at most. Only a non-finite span,
    // whose count no edge lowers, is left over the cap: then each axis holds at most the cube
    // root of it.
    std::int64_t total = fit();
    for (int pass = 0; total > max_cells && pass < 64; ++pass) {
      edge *= std::cbrt(static_cast<real>(total) / static_cast<real>(max_cells)) * 1.0001;
      total = fit();
    }
    if (total > max_cells) {
      const int per_axis = clamped_count(std::cbrt(static_cast<real>(max_cells)), 1, kMaxCellsPerAxis);
      g.nx = g.nx < per_axis ? g.nx : per_axis;
      g.ny = g.ny < per_axis ? g.ny : per_axis;
      g.nz = g.nz < per_axis ? g.nz : per_axis;
    }
    // Cells at least `edge` wide along every axis: the edge is the largest of span / n.
    if (span.x / g.nx > edge) edge = span.x / g.nx;
    if (span.y / g.ny > edge) edge = span.y / g.ny;
    if (span.z / g.nz > edge) edge = span.z / g.nz;
    g.inv_edge = 1.0 / edge;
    return g;
  }

  static constexpr int kMaxCellsPerAxis = 1 << 20;
  static constexpr std::int64_t kDefaultMaxCells = std::int64_t{1} << 22;

  KOKKOS_INLINE_FUNCTION int num_cells() const { return nx * ny * nz; }
  //! Cell coordinate along one axis, clamped: particles outside the grid share its border
  //! cells, which keeps every pair within the cutoff in the same or adjacent cells. Defined for
  //! every coordinate (a particle that has flown off to 1e300, inf or NaN lands in a border
  //! cell; the guard reports it after the step).
  KOKKOS_INLINE_FUNCTION static int clamp_index(real coord, real origin, real inv_edge, int n) {
    return clamped_cell((coord - origin) * inv_edge, n);
  }
  KOKKOS_INLINE_FUNCTION void cell_of(const Vec3& p, int& cx, int& cy, int& cz) const {
    cx = clamp_index(p.x, origin.x, inv_edge, nx);
    cy = clamp_index(p.y, origin.y, inv_edge, ny);
    cz = clamp_index(p.z, origin.z, inv_edge, nz);
  }
  KOKKOS_INLINE_FUNCTION int flat(int cx, int cy, int cz) const { return (cz * ny + cy) * nx + cx; }
};

//! Binned particles: cell_start(c) .. cell_start(c+1) index into `particles`.
template <class MemSpace>
struct CellList {
  CellGrid grid;
  Kokkos::View<int*, MemSpace> cell_of;     //!< flat cell per particle
  Kokkos::View<int*, MemSpace> cell_count;  //!< particles per cell (scratch)
  Kokkos::View<int*, MemSpace> cell_start;  //!< exclusive scan, num_cells + 1 entries
  Kokkos::View<int*, MemSpace> particles;   //!< particle indices, grouped by cell
};

}  // namespace granmix
