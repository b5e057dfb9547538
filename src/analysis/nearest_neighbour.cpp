// The nearest-neighbour mixing index (see nearest_neighbour.hpp).
#include "analysis/nearest_neighbour.hpp"

#include "analysis/particle_order.hpp"
#include "analysis/radius_search_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace granmix::analysis {

namespace {

//! A cell edge that puts about k points in a cell of the points' bounding box (in the
//! dimensions the points span), so that the k nearest usually lie in the 3 x 3 x 3 block: only
//! the search's cost depends on it, the result does not.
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
  return std::pow(volume * k / static_cast<double>(n), 1.0 / dims);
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
  std::vector<std::pair<double, std::size_t>> near;  // (squared distance, index): ties by index, i.e. by id
  std::uint64_t other = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double* xi = &pos[3 * i];
    const std::array<int, 3> c = grid.coords(xi);
    for (int reach = 1;; ++reach) {
      near.clear();
      grid.for_each_in_block(c, reach, [&](std::size_t j) {
        if (j == i) return;
        const double dx = pos[3 * j] - xi[0], dy = pos[3 * j + 1] - xi[1], dz = pos[3 * j + 2] - xi[2];
        near.emplace_back(dx * dx + dy * dy + dz * dz, j);
      });
      const double covered = grid.covered_distance(c, reach);
      if (near.size() < kk && covered != HUGE_VAL) continue;
      std::nth_element(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(kk - 1), near.end());
      // Every point outside the block is farther than `covered` (the margin covers the rounding
      // of the cell index): the k found are the k nearest of all.
      const double bound = covered * (1 - 1e-9);
      if (covered == HUGE_VAL || near[kk - 1].first <= bound * bound) break;
    }
    for (std::size_t m = 0; m < kk; ++m)
      if (cls[near[m].second] != cls[i]) ++other;
  }
  const double mean_other = static_cast<double>(other) / (static_cast<double>(kk) * static_cast<double>(n));
  const double random_mean = 2.0 * static_cast<double>(small) * static_cast<double>(n - small) /
                             (static_cast<double>(n) * static_cast<double>(n - 1));
  return mean_other / random_mean;
}

}  // namespace granmix::analysis
