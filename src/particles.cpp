// The host-side helpers of the particle store (particles.hpp).
#include <granmix/particles.hpp>

namespace granmix {

void set_sphere_properties(HostParticles& s, real density) {
  const real pi = 3.14159265358979323846;
  for (int i = 0; i < s.size(); ++i) {
    const real r = s.radius(i);
    s.mass(i) = density * (4.0 / 3.0) * pi * r * r * r;
    s.inertia(i) = 0.4 * s.mass(i) * r * r;
  }
}

}  // namespace granmix
