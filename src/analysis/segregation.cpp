// Mean heights by radius class and the packed-bed height (see segregation.hpp).
#include "analysis/segregation.hpp"

#include <granmix/float_index.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>

namespace granmix::analysis {

RadiusClasses radius_classes(double rmin, double rmax, double fraction) {
  if (!(rmin >= 0 && rmax >= rmin)) throw std::invalid_argument("radius_classes: need 0 <= rmin <= rmax");
  if (!(fraction > 0 && fraction <= 1)) throw std::invalid_argument("radius_classes: need 0 < fraction <= 1");
  const double band = fraction * (rmax - rmin);
  RadiusClasses c;
  c.small = {rmin, rmin + band};
  c.large = {rmax - band, rmax};
  return c;
}

double mean_height(const std::vector<double>& y, const std::vector<double>& r, double r1, double r2) {
  if (y.size() != r.size()) throw std::invalid_argument("mean_height: y and r must have one value per particle");
  double sum = 0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (r[i] >= r1 && r[i] <= r2) {
      sum += y[i];
      ++count;
    }
  }
  return count > 0 ? sum / static_cast<double>(count) : std::numeric_limits<double>::quiet_NaN();
}

double bed_height(const std::vector<double>& x, const std::vector<double>& r, const BedFootprint& bed) {
  if (x.size() != 3 * r.size()) throw std::invalid_argument("bed_height: x must hold 3 values per radius");
  if (bed.up_axis < 0 || bed.up_axis > 2) throw std::invalid_argument("bed_height: up_axis must be 0, 1 or 2");
  if (!(bed.column > 0)) throw std::invalid_argument("bed_height: column must be > 0");
  const int axes[2] = {bed.up_axis == 0 ? 1 : 0, bed.up_axis == 2 ? 1 : 2};
  int n[2];
  double edge[2];
  for (int k = 0; k < 2; ++k) {
    const double extent = bed.hi[k] - bed.lo[k];
    if (!(extent > 0)) throw std::invalid_argument("bed_height: empty footprint");
    n[k] = clamped_count(extent / bed.column, 1, std::numeric_limits<int>::max());
    edge[k] = extent / n[k];
  }
  // -inf marks a column without particles.
  const double none = -std::numeric_limits<double>::infinity();
  std::vector<double> top(static_cast<std::size_t>(n[0]) * n[1], none);
  for (std::size_t i = 0; i < r.size(); ++i) {
    int cell[2] = {0, 0};
    bool inside = true;
    for (int k = 0; k < 2; ++k) {
      const double u = x[3 * i + axes[k]];
      inside = inside && u >= bed.lo[k] && u <= bed.hi[k];
      if (inside) cell[k] = clamped_cell((u - bed.lo[k]) / edge[k], n[k]);
    }
    if (!inside) continue;
    double& t = top[static_cast<std::size_t>(cell[0]) * n[1] + cell[1]];
    t = std::max(t, x[3 * i + bed.up_axis] + r[i] - bed.floor);
  }
  std::vector<double> filled;
  filled.reserve(top.size());
  for (double t : top)
    if (t != none) filled.push_back(t);
  return median(std::move(filled));
}

double median(std::vector<double> values) {
  const std::size_t n = values.size();
  if (n == 0) return 0.0;
  std::sort(values.begin(), values.end());
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace granmix::analysis
