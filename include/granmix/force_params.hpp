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
  real guard_body_overlap = 1e300;  //!< overlap / radius of a wall or bar contact that trips it
};

//! The wall and bar limit that goes with a pair limit (<= 0: the overlap check is off): at
//! most 1 of the radius, where the centre reaches the plane or the bar's face and the particle
//! is on its way through.
inline real body_overlap_limit(real pair_limit) {
  return pair_limit <= 0 ? 1e300 : (pair_limit < 1.0 ? pair_limit : 1.0);
}

}  // namespace granmix
