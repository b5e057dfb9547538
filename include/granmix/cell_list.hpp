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

  //! Grid from lo with cubic cells of edge at least min_edge, enough of them to cover [lo, hi]
  //! along each axis, and at most max_cells in all. The cap is on the total, not per axis: a
  //! long bed (the benchmark's replicas side by side along z) keeps cells of the cutoff's size,
  //! where a per-axis cap would widen the cells of every axis with the longest one and the
  //! 27-cell stencil would scan ever more candidates per particle. Only a domain far larger than
  //! its particles (engine_max_cells bounds the cell arrays' memory by the particle count) gets
  //! larger cells. Correct for any grid: coordinates are clamped into the border cells, which
  //! keeps two particles within the cutoff in the same or adjacent cells even outside [lo, hi];
  //! a min_edge that is not a positive number gives one cell for everything.
  static CellGrid covering(const Vec3& lo, const Vec3& hi, real min_edge, std::int64_t max_cells = kDefaultMaxCells) {
    CellGrid g;
    g.origin = lo;
    if (!(min_edge > 0) || !(min_edge < kHuge)) {
      g.inv_edge = 0;
      return g;
    }
    if (max_cells < 1) max_cells = 1;
    if (max_cells > kMaxTotalCells) max_cells = kMaxTotalCells;
    const Vec3 span = hi - lo;
    real edge = min_edge;
    const auto fit = [&]() {
      auto cells = [&](real len) { return clamped_count(std::ceil(len / edge), 1, kMaxCellsPerAxis); };
      g.nx = cells(span.x);
      g.ny = cells(span.y);
      g.nz = cells(span.z);
      return static_cast<std::int64_t>(g.nx) * g.ny * g.nz;
    };
    // Each pass widens the cells by the cube root of the excess (and a little more, so that the
    // rounding up of the counts cannot stall it); a few passes at most. Only a non-finite span,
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
    g.inv_edge = 1.0 / edge;
    return g;
  }

  //! The engine's cap on the cells of a grid for n particles: 4 per particle (8 bytes each in
  //! the cell arrays, a few per cent of a particle's memory), at least 2^16.
  static std::int64_t engine_max_cells(int n) {
    const std::int64_t per_particle = 4 * static_cast<std::int64_t>(n);
    return per_particle > (std::int64_t{1} << 16) ? per_particle : std::int64_t{1} << 16;
  }

  static constexpr int kMaxCellsPerAxis = 1 << 20;  //!< within the 21 bits per axis of the curve keys
  static constexpr std::int64_t kMaxTotalCells = (std::int64_t{1} << 30);  //!< flat indices and counts are int
  static constexpr std::int64_t kDefaultMaxCells = std::int64_t{1} << 22;
  static constexpr real kHuge = 1e300;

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
  Kokkos::View<int*, MemSpace> cell_of;     //!< cell per particle: flat index, or rank along a curve
  Kokkos::View<int*, MemSpace> cell_count;  //!< particles per cell (scratch)
  Kokkos::View<int*, MemSpace> cell_start;  //!< exclusive scan, num_cells + 1 entries
  Kokkos::View<int*, MemSpace> particles;   //!< particle indices, grouped by cell
};

}  // namespace granmix
