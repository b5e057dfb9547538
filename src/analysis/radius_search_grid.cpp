// The analysis's neighbour grid (see radius_search_grid.hpp).
#include "analysis/radius_search_grid.hpp"

#include <granmix/float_index.hpp>

#include <limits>

namespace granmix::analysis {

RadiusSearchGrid::RadiusSearchGrid(const std::vector<double>& x, double edge) {
  const std::size_t n = x.size() / 3;
  std::array<double, 3> extent{};
  for (int k = 0; k < 3; ++k) {
    double lo = n > 0 ? x[static_cast<std::size_t>(k)] : 0.0, hi = lo;
    for (std::size_t i = 1; i < n; ++i) {
      lo = std::min(lo, x[3 * i + k]);
      hi = std::max(hi, x[3 * i + k]);
    }
    lo_[k] = lo;
    extent[k] = hi - lo;
  }
  // The margin keeps the edge strictly above the length asked for, so rounding in the cell
  // index of a pair at exactly that distance cannot put them two cells apart.
  double e = edge * (1 + 1e-9);
  const double max_cells = 4.0 * static_cast<double>(n) + 64.0;
  for (;;) {
    double cells = 1;
    for (int k = 0; k < 3; ++k) cells *= std::max(1.0, std::floor(extent[k] / e));
    if (cells <= max_cells) break;
    e *= 2;
  }
  for (int k = 0; k < 3; ++k) {
    n_[k] = clamped_count(extent[k] / e, 1, std::numeric_limits<int>::max());
    edge_[k] = extent[k] > 0 ? extent[k] / n_[k] : 1.0;
  }
  // Counting sort by cell: within a cell the points keep increasing index order.
  cell_of_.resize(n);
  start_.assign(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2] + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    cell_of_[i] = linear(coords(&x[3 * i]));
    ++start_[cell_of_[i] + 1];
  }
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  order_.resize(n);
  std::vector<std::size_t> next(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) order_[next[cell_of_[i]]++] = i;
}

std::array<int, 3> RadiusSearchGrid::coords(const double* p) const {
  std::array<int, 3> c{};
  for (int k = 0; k < 3; ++k) c[k] = clamped_cell((p[k] - lo_[k]) / edge_[k], n_[k]);
  return c;
}

}  // namespace granmix::analysis
