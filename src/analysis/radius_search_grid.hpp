#pragma once
//! The analysis's neighbour search on the host, shared by the local mean velocity of Pi (all
//! neighbours within R_V) and the nearest-neighbour mixing index (the k nearest): points binned
//! into a regular grid over their bounding box, cells of edge >= a given length per axis, so
//! that every point within `reach` cell edges of a point lies in the block of cells `reach`
//! cells around its cell (the 3 x 3 x 3 block for reach 1).
//!
//! Order: within a cell the points keep increasing index order, and a block is visited by
//! cells in z, then y, then x order, so equal input gives equal output (a caller that needs the
//! same result for any storage order gives the points in a fixed order, e.g. by particle id).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace granmix::analysis {

class RadiusSearchGrid {
 public:
  //! x: 3 values per point (row-major), finite (the caller checks); edge > 0: the shortest cell
  //! edge wanted. A stray far-away point would make the grid huge, so the edge is doubled
  //! (still correct, slower) until there are at most about 4 cells per point.
  RadiusSearchGrid(const std::vector<double>& x, double edge);

  //! The cell of a position p (3 values), clamped into the grid.
  std::array<int, 3> coords(const double* p) const;

  //! Calls f(j) for every point j in the cells next to (and including) cell c.
  template <class F>
  void for_each_near(const std::array<int, 3>& c, F&& f) const {
    for_each_in_block(c, 1, f);
  }

  //! Calls f(j) for every point j in the cells at most `reach` cells from c along each axis.
  template <class F>
  void for_each_in_block(const std::array<int, 3>& c, int reach, F&& f) const {
    for (int cz = std::max(0, c[2] - reach); cz <= std::min(n_[2] - 1, c[2] + reach); ++cz) {
      for (int cy = std::max(0, c[1] - reach); cy <= std::min(n_[1] - 1, c[1] + reach); ++cy) {
        for (int cx = std::max(0, c[0] - reach); cx <= std::min(n_[0] - 1, c[0] + reach); ++cx) {
          const std::size_t cell = linear({cx, cy, cz});
          for (std::size_t s = start_[cell]; s < start_[cell + 1]; ++s) f(order_[s]);
        }
      }
    }
  }

  //! The points in the grid's order: slot s holds point point_at(s), cell after cell (in z, then
  //! y, then x order), each cell's points in increasing index order.
  std::size_t point_at(std::size_t slot) const { return order_[slot]; }

  //! Calls f(begin, end) for each range of slots that together hold the block of `reach` around
  //! c: one per z and y of the block, whose cells along x are consecutive. The slots come in the
  //! order for_each_in_block visits the points.
  template <class F>
  void for_each_run(const std::array<int, 3>& c, int reach, F&& f) const {
    const int x0 = std::max(0, c[0] - reach), x1 = std::min(n_[0] - 1, c[0] + reach);
    for (int cz = std::max(0, c[2] - reach); cz <= std::min(n_[2] - 1, c[2] + reach); ++cz)
      for (int cy = std::max(0, c[1] - reach); cy <= std::min(n_[1] - 1, c[1] + reach); ++cy)
        f(start_[linear({x0, cy, cz})], start_[linear({x1, cy, cz}) + 1]);
  }

  //! Every point closer than this to a point of cell c lies in the block of `reach` around c:
  //! reach times the edge of each axis along which the block stops short of the grid's end
  //! (the smallest of them), HUGE_VAL where the block is the whole grid. Up to the rounding of
  //! the cell index, which a caller allows for with a relative margin.
  double covered_distance(const std::array<int, 3>& c, int reach) const {
    double d = HUGE_VAL;
    for (int k = 0; k < 3; ++k)
      if (c[k] - reach > 0 || c[k] + reach < n_[k] - 1) d = std::min(d, reach * edge_[k]);
    return d;
  }

 private:
  std::size_t linear(const std::array<int, 3>& c) const {
    return (static_cast<std::size_t>(c[2]) * n_[1] + c[1]) * n_[0] + c[0];
  }

  std::array<double, 3> lo_{}, edge_{};
  std::array<int, 3> n_{};
  std::vector<std::size_t> cell_of_, start_, order_;
};

}  // namespace granmix::analysis
