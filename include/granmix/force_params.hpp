#pragma once
//! The non-particle inputs of one force evaluation, a plain value passed to the kernel.
#include <granmix/contact_law.hpp>
#include <granmix/walls.hpp>

namespace granmix {

//! Everything a force evaluation needs besides the particle state.
struct ForceParams {
  ContactParams particle;  //!< particle-particle contacts
  ContactParams wall;      //!< particle-wall and particle-bar contacts
  Vec3 gravity{0, 0, 0};
  real dt = 0;
  PlaneWalls planes;
  BarState bar;
  real guard_overlap = 1e300;  //!< overlap / reduced radius that trips the guard
  //! overlap / radius of a wall or bar contact that trips the guard: at most 1, where the
  //! centre reaches the plane or the bar's face and a particle would be on its way through
  real guard_body_overlap = 1.0;
};

}  // namespace granmix
