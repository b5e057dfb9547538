// The checks of a bed (see bed_check.hpp).
#include "bed_check.hpp"

#include "input_error.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace granmix {

CentreProblem check_centre(const Scene& s, const double* c, bool whole_box) {
  if (whole_box) {
    for (int a = 0; a < 3; ++a)
      if (c[a] < s.domain.min[a] || c[a] > s.domain.max[a]) return {CentreProblem::outside_box, a};
  } else {
    for (int w = 0; w < 6; ++w) {
      const int axis = w / 2;
      if (s.domain.walls[w] && (w % 2 == 0 ? c[axis] < s.domain.min[axis] : c[axis] > s.domain.max[axis]))
        return {CentreProblem::beyond_wall, w};
    }
  }
  if (s.stirrer) {
    const StirrerSpec& b = *s.stirrer;
    if (c[0] > b.start[0] && c[0] < b.start[0] + b.size[0] && c[1] > b.start[1] && c[1] < b.start[1] + b.size[1])
      return {CentreProblem::inside_bar, -1};
  }
  return {};
}

void check_bed_masses(const HostParticles& p, const Scene& s) {
  for (int i = 0; i < p.size(); ++i)
    if (!std::isnormal(p.mass(i)) || !std::isnormal(p.inertia(i)) || !(p.mass(i) > 0) || !(p.inertia(i) > 0))
      throw InputError("material.density", "scene error: material.density = " + message_number(s.material.density) +
                                               " kg/m^3 gives particle " + std::to_string(i) +
                                               " (r = " + message_number(p.radius(i)) + " m) a mass of " +
                                               message_number(p.mass(i)) + " kg and " + "a moment of inertia of " +
                                               message_number(p.inertia(i)) + " kg m^2: both must be finite and > 0");
}

}  // namespace granmix
