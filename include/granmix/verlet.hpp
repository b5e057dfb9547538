#pragma once
//! Velocity Verlet's step-size factors (the scheme: kernels/verlet_step.hpp).
#include <granmix/types.hpp>

namespace granmix {

struct VerletFactors {
  real dt = 0, half_dt = 0;
  static VerletFactors make(real dt) { return {dt, 0.5 * dt}; }
};

}  // namespace granmix
