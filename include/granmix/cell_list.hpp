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

  //! Grid over [lo, hi] with cells of edge at least min_edge (and at most max_cells_per_axis per axis).
  static CellGrid covering(const Vec3& lo, const Vec3& hi, real min_edge, int max_cells_per_axis = 512) {
    CellGrid g;
    g.origin = lo;
    const Vec3 span = hi - lo;
    auto cells = [&](real len) { return clamped_count(len / min_edge, 1, max_cells_per_axis); };
    g.nx = cells(span.x);
    g.ny = cells(span.y);
    g.nz = cells(span.z);
    // Cells at least min_edge wide along every axis: edge = max over axes of span/n.
    real edge = min_edge;
    if (span.x / g.nx > edge) edge = span.x / g.nx;
    if (span.y / g.ny > edge) edge = span.y / g.ny;
    if (span.z / g.nz > edge) edge = span.z / g.nz;
    g.inv_edge = 1.0 / edge;
    return g;
  }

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
