#pragma once
//! The non-particle inputs of one force evaluation, a plain value passed to the kernel.
#include <granmix/contact_law.hpp>
#include <granmix/walls.hpp>

namespace granmix {

//! Everything a force evaluation needs besides the particle state (and the guard's limits,
//! which travel with the DeviceGuard, guard.hpp).
struct ForceParams {
  ContactParams particle;  //!< particle-particle contacts
  ContactParams wall;      //!< particle-wall and particle-bar contacts
  Vec3 gravity{0, 0, 0};
  real dt = 0;
  PlaneWalls planes;
  BarState bar;
};

}  // namespace granmix
