#pragma once
//! From a scene and its bed to the engine's EngineConfig.
#include "bed.hpp"

namespace granmix {

//! Shortest collision time of the bed under the scene's law (contact_time.hpp): the smallest
//! particles against each other (r_eff = rmin/2, m_eff = m_min/2, particle material) and, when
//! the scene has a wall or a bar, against one (r_eff = rmin, m_eff = m_min, wall material).
//! Hertz uses the characteristic approach speed characteristic_speed().
double shortest_contact_time(const Scene& scene, const BedExtent& bed);
//! Hertz impact speed: max(1 m/s, sqrt(2 |g| bed.height), 2 bed.vmax, bar speed 2 stroke / period).
double characteristic_speed(const Scene& scene, const BedExtent& bed);
//! time.dt, or dt_safety * shortest_contact_time for dt = "auto".
double resolve_dt(const Scene& scene, const BedExtent& bed);

//! Contact parameters, law, gravity, planes (slot k = 2 axis + (0 "-", 1 "+") at the domain's
//! min/max), bar (full domain z span, at rest at its start), binning grid (the domain box
//! stretched along "up" to bed.height) and dt. Throws std::invalid_argument for an empty bed.
EngineConfig make_engine_config(const Scene& scene, const BedExtent& bed);
inline EngineConfig make_engine_config(const Scene& scene, const PreparedBed& bed) {
  return make_engine_config(scene, bed.extent);
}

}  // namespace granmix
