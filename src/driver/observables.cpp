// Energies of a host store, summed in gid order (see observables.hpp).
#include "driver/observables.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace granmix {

BedEnergies bed_energies(const HostParticles& s) {
  std::vector<int> order(static_cast<std::size_t>(s.size()));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&s](int a, int b) { return s.gid(a) < s.gid(b); });
  BedEnergies e;
  for (const int i : order) {
    const double v2 = s.v(i, 0) * s.v(i, 0) + s.v(i, 1) * s.v(i, 1) + s.v(i, 2) * s.v(i, 2);
    const double w2 = s.w(i, 0) * s.w(i, 0) + s.w(i, 1) * s.w(i, 1) + s.w(i, 2) * s.w(i, 2);
    e.kinetic += 0.5 * s.mass(i) * v2;
    e.rotational += 0.5 * s.inertia(i) * w2;
    e.mass += s.mass(i);
    e.max_speed = std::max(e.max_speed, std::sqrt(v2));
  }
  return e;
}

}  // namespace granmix
