#pragma once
//! Bed preparation: the initial particle state of a scene, generated (seeded random
//! non-overlapping insertion) or read from a CSV file. Kokkos must be initialized
//! (the store holds host Views).
#include "bed_extent.hpp"
#include "scene.hpp"

#include <granmix/particles.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>

namespace granmix {

//! "Up" is opposite to gravity's largest component (ties: the first axis); +y without gravity.
struct UpAxis {
  int axis = 1;  //!< 0, 1, 2 for x, y, z
  int sign = 1;  //!< +1: up is +axis, -1: up is -axis
};
UpAxis up_axis(const std::array<double, 3>& gravity);
//! |g| [m/s^2].
inline double gravity_norm(const std::array<double, 3>& g) {
  return std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
}

struct PreparedBed {
  HostParticles particles;  //!< gid = 0..N-1 in row order, mass and inertia set, history zero
  BedExtent extent;
};

//! The scene's initial bed: particles.file if given, else count particles drawn from the
//! distribution and inserted at random, without overlaps (gap: 1% of the radii sum), in the
//! domain box (bar excluded), filling it from the bottom up and continuing in a column of the
//! same footprint above it when they do not fit loosely. Deterministic for a given seed.
//! Throws InputError when the file is bad or the particles cannot be placed.
PreparedBed make_initial_bed(const Scene& scene);

//! The domain's size in largest diameters is bounded so that the grids over it stay small and
//! their integer cell counts cannot overflow: every extent at most kMaxDiametersPerAxis
//! diameters 2 rmax, and the floor (the two axes across "up", what the insertion grid covers
//! per layer) at most kMaxFloorCells cells of one diameter. Throws InputError naming
//! domain.max (for a generated bed with radius_key = "particles.radius_max", the bound is
//! stated in it too).
constexpr double kMaxDiametersPerAxis = 1e6;
constexpr double kMaxFloorCells = 1e6;
void check_domain_scale(const Scene& scene, double rmax);

//! Radius, reach and speed bounds of any bed (e.g. one restored from a checkpoint).
BedExtent measure_bed(const Scene& scene, const HostParticles& particles);

//! The scene's radii in draw order (gid order of a generated bed).
std::vector<double> draw_radii(const ParticlesSpec& spec, std::mt19937_64& rng);
//! Uniform in [0, 1) from the top 53 bits: the same on every compiler (unlike std::uniform_real_distribution).
inline double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

//! Reads a CSV bed (header x,y,z,vx,vy,vz,wx,wy,wz,r, columns in any order); every particle
//! must lie in the domain box and not inside the bar. mass/inertia from material.density.
//! Throws InputError naming the file and line.
HostParticles read_bed_csv(const std::string& path, const Scene& scene);
//! Writes x,y,z,vx,vy,vz,wx,wy,wz,r rows in gid order, shortest exact decimal form.
//! Throws std::runtime_error if the file cannot be written.
void write_bed_csv(const std::string& path, const HostParticles& particles);

}  // namespace granmix
