#pragma once
//! Scalar observables of a host particle store, as written to /timeseries. Sums run over
//! particles in gid order, not storage order (which changes at every neighbor-list rebuild
//! and with the thread count), so a time series is bitwise reproducible.
#include <granmix/particles.hpp>

namespace granmix {

struct BedEnergies {
  double kinetic = 0;     //!< sum 1/2 m |v|^2 [J]
  double rotational = 0;  //!< sum 1/2 I |w|^2 [J]
  double mass = 0;        //!< total mass [kg]
  double max_speed = 0;   //!< largest |v| [m/s]
};

BedEnergies bed_energies(const HostParticles& s);

}  // namespace granmix
