#pragma once
//! The perturbation of an ensemble member's initial velocities (scene [ensemble]).
#include <granmix/particles.hpp>

#include <scene/scene.hpp>

#include <cstdint>

namespace granmix {

//! A number uniform in [-1, 1) from (member, particle id, component) alone: the same particle
//! gets the same kick whatever its place in the store and on every backend.
double perturbation_unit(std::uint64_t member, std::int64_t gid, int component);

//! Adds velocity_perturbation * perturbation_unit(member, gid, d) to each velocity component
//! v(i, d) of `particles`; nothing when velocity_perturbation is 0. Angular velocities and
//! positions are left as they are.
void perturb_velocities(HostParticles& particles, const EnsembleSpec& ensemble);

}  // namespace granmix
