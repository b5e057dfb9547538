#pragma once
//! The bounds of a bed that the engine configuration is made from (and a checkpoint records,
//! so that a restart rebuilds the same configuration). A plain struct: io/checkpoint.hpp
//! includes it without linking the scene layer.
namespace granmix {

//! What the engine configuration needs to know about the bed actually used.
struct BedExtent {
  double rmin = 0, rmax = 0;  //!< smallest and largest radius [m]
  //! Reach of the bed along "up", measured from the domain's bottom face (the face gravity
  //! points to): the largest (height + radius) of a particle, and at least the domain's height.
  double height = 0;
  double vmax = 0;  //!< largest particle speed [m/s]
};

}  // namespace granmix
