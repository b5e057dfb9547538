// Mean column height of a bed (see bed_height.hpp).
#include "driver/bed_height.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace granmix {

double mean_column_height(const std::vector<double>& x, const std::vector<double>& r, const BedColumns& c) {
  if (x.size() != 3 * r.size()) throw std::invalid_argument("mean_column_height: x must hold 3 values per radius");
  if (c.up_axis < 0 || c.up_axis > 2) throw std::invalid_argument("mean_column_height: up_axis must be 0, 1 or 2");
  if (!(c.width > 0)) throw std::invalid_argument("mean_column_height: width must be > 0");
  const int axes[2] = {c.up_axis == 0 ? 1 : 0, c.up_axis == 2 ? 1 : 2};
  int n[2];
  double edge[2];
  for (int k = 0; k < 2; ++k) {
    const double extent = c.hi[k] - c.lo[k];
    if (!(extent > 0)) throw std::invalid_argument("mean_column_height: empty footprint");
    n[k] = std::max(1, static_cast<int>(std::ceil(extent / c.width - 1e-9)));
    edge[k] = extent / n[k];
  }
  std::vector<double> top(static_cast<std::size_t>(n[0]) * n[1], 0.0);
  for (std::size_t i = 0; i < r.size(); ++i) {
    int cell[2];
    bool inside = true;
    for (int k = 0; k < 2; ++k) {
      const double u = x[3 * i + axes[k]];
      if (!(u >= c.lo[k] && u <= c.hi[k])) inside = false;
      cell[k] = std::min(n[k] - 1, static_cast<int>((u - c.lo[k]) / edge[k]));
    }
    if (!inside) continue;
    double& t = top[static_cast<std::size_t>(cell[0]) * n[1] + cell[1]];
    t = std::max(t, x[3 * i + c.up_axis] + r[i] - c.floor);
  }
  double sum = 0;
  for (double t : top) sum += t;
  return sum / static_cast<double>(top.size());
}

}  // namespace granmix
