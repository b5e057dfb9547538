// The nearest-neighbour mixing index (see nearest_neighbour.hpp).
#include "analysis/nearest_neighbour.hpp"

#include "analysis/particle_order.hpp"
#include "analysis/radius_search_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace granmix::analysis {

namespace {

//! Points per search cell, as a fraction of k. At a uniform density with m points per cell of
//! edge e the k nearest lie within e (3 k / (4 pi m))^(1/3), and every point within e of a
//! point lies in its 3 x 3 x 3 block, so m above 3 k / (4 pi), about k / 4, keeps the search
//! to that block nearly always (the bed is denser in places and sparser at its surface); fewer
//! points per cell scan the 5 x 5 x 5 block more often, more scan more candidates in each
//! block (27 m). Measured on the settled paper bed (k = 12, perf/bench_analysis.cpp): 0.3, 0.5
//! and 1.0 of k give 2.44, 2.00 and 2.29 ms at 1.6k particles. Only the search's cost depends
//! on it, the result does not.
constexpr double kPointsPerCellPerNeighbour = 0.5;

//! A cell edge that puts about kPointsPerCellPerNeighbour k points in a cell of the points'
//! bounding box (in the dimensions the points span).
double search_edge(const std::vector<double>& x, int k) {
  const std::size_t n = x.size() / 3;
  double volume = 1;
  int dims = 0;
  for (int a = 0; a < 3; ++a) {
    double lo = x[static_cast<std::size_t>(a)], hi = lo;
    for (std::size_t i = 1; i < n; ++i) {
      lo = std::min(lo, x[3 * i + a]);
      hi = std::max(hi, x[3 * i + a]);
    }
    if (hi > lo) {
      volume *= hi - lo;
      ++dims;
    }
  }
  if (dims == 0) return 1.0;  // every point in one place: one cell
  return std::pow(volume * kPointsPerCellPerNeighbour * k / static_cast<double>(n), 1.0 / dims);
}

}  // namespace

double nearest_neighbour_index(const std::vector<double>& x, const std::vector<std::int64_t>& id,
                               const std::vector<SizeClass>& classes, int k) {
  if (x.size() != 3 * id.size() || classes.size() != id.size())
    throw std::invalid_argument(
        "nearest_neighbour_index: x (3 per particle), id and classes must describe the same "
        "particles");
  if (k < 1) throw std::invalid_argument("nearest_neighbour_index: k must be >= 1");
  // The particles of the two classes in id order: index order is id order from here on.
  std::vector<double> pos;
  std::vector<SizeClass> cls;
  for (const std::size_t i : order_by_id(id, "nearest_neighbour_index")) {
    if (classes[i] == SizeClass::neither) continue;
    pos.insert(pos.end(), {x[3 * i], x[3 * i + 1], x[3 * i + 2]});
    cls.push_back(classes[i]);
  }
  const std::size_t n = cls.size();
  const auto small = static_cast<std::size_t>(std::count(cls.begin(), cls.end(), SizeClass::small));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (small == 0 || small == n || n <= static_cast<std::size_t>(k)) return nan;

  const RadiusSearchGrid grid(pos, search_edge(pos, k));
  const auto kk = static_cast<std::size_t>(k);
  // The positions in the grid's order: a block's candidates are read in a few contiguous runs.
  std::vector<double> gx(n), gy(n), gz(n);
  std::vector<std::size_t> gj(n);
  for (std::size_t s = 0; s < n; ++s) {
    const std::size_t j = grid.point_at(s);
    gx[s] = pos[3 * j], gy[s] = pos[3 * j + 1], gz[s] = pos[3 * j + 2], gj[s] = j;
  }
  // The k nearest found so far, nearest first, by (squared distance, index): ties by index,
  // i.e. by id. Kept sorted by insertion; most candidates are farther than the k-th and cost
  // one comparison.
  struct Near {
    double d2;
    std::size_t j;
    bool operator<(const Near& o) const { return d2 < o.d2 || (d2 == o.d2 && j < o.j); }
  };
  std::vector<Near> near(kk);
  std::vector<double> run_d2;
  std::uint64_t other = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double xi = pos[3 * i], yi = pos[3 * i + 1], zi = pos[3 * i + 2];
    const std::array<int, 3> c = grid.coords(&pos[3 * i]);
    std::size_t found = 0;
    const auto scan = [&](const std::size_t begin, const std::size_t end) {
      run_d2.resize(end - begin);
      for (std::size_t s = begin; s < end; ++s) {
        const double dx = gx[s] - xi, dy = gy[s] - yi, dz = gz[s] - zi;
        run_d2[s - begin] = dx * dx + dy * dy + dz * dz;
      }
      for (std::size_t s = begin; s < end; ++s) {
        const Near candidate{run_d2[s - begin], gj[s]};
        if (candidate.j == i) continue;
        std::size_t at = found;
        if (found < kk)
          ++found;
        else if (candidate < near[kk - 1])
          at = kk - 1;
        else
          continue;
        for (; at > 0 && candidate < near[at - 1]; --at) near[at] = near[at - 1];
        near[at] = candidate;
      }
    };
    for (int reach = 1;; ++reach) {
      found = 0;
      grid.for_each_run(c, reach, scan);
      const double covered = grid.covered_distance(c, reach);
      if (found < kk && covered != HUGE_VAL) continue;
      // Every point outside the block is farther than `covered` (the margin covers the rounding
      // of the cell index): the k found are the k nearest of all.
      const double bound = covered * (1 - 1e-9);
      if (covered == HUGE_VAL || near[kk - 1].d2 <= bound * bound) break;
    }
    for (std::size_t m = 0; m < kk; ++m)
      if (cls[near[m].j] != cls[i]) ++other;
  }
  const double mean_other = static_cast<double>(other) / (static_cast<double>(kk) * static_cast<double>(n));
  const double random_mean = 2.0 * static_cast<double>(small) * static_cast<double>(n - small) /
                             (static_cast<double>(n) * static_cast<double>(n - 1));
  return mean_other / random_mean;
}

}  // namespace granmix::analysis
