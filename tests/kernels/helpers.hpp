#pragma once
// Small builders shared by the kernel tests.
#include <granmix/simulation.hpp>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

namespace granmix::test {

constexpr real kPi = 3.14159265358979323846;

struct Ball {
  Vec3 x, v, w;
  real r;
};

inline HostParticles make_store(const std::vector<Ball>& balls, real density) {
  HostParticles s(static_cast<int>(balls.size()));
  for (int i = 0; i < s.size(); ++i) {
    const Ball& b = balls[i];
    store(s.x, i, b.x);
    store(s.v, i, b.v);
    store(s.w, i, b.w);
    s.radius(i) = b.r;
    s.gid(i) = i;
  }
  set_sphere_properties(s, density);
  return s;
}

//! The paper's material (Table 1), with walls of the same material.
inline EngineConfig paper_config() {
  EngineConfig c;
  c.particle = ContactParams::from_material(1e7, 0.2, 3e6, 100, 100, 0.5);
  c.wall = c.particle;
  c.dt = 1e-5;
  c.gravity = {0, -10, 0};
  c.grid_lo = {0, 0, 0};
  c.grid_hi = {0.2, 0.4, 0.2};
  return c;
}

inline void box_walls(EngineConfig& c, const Vec3& lo, const Vec3& hi, bool open_top = true) {
  const real pos[6] = {lo.x, hi.x, lo.y, hi.y, lo.z, hi.z};
  for (int k = 0; k < 6; ++k) {
    c.planes.position[k] = pos[k];
    c.planes.active[k] = !(open_top && k == 3);
  }
  c.grid_lo = lo;
  c.grid_hi = hi;
}

//! A loose random polydisperse bed on a lattice of sites (no overlaps), deterministic per seed.
inline std::vector<Ball> lattice_bed(int n, real rmin, real rmax, const Vec3& lo, const Vec3& hi, unsigned seed,
                                     real jitter_speed = 0.0) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<real> u(0, 1);
  const real pitch = 2 * rmax * 1.02;
  const int nx = static_cast<int>((hi.x - lo.x) / pitch), nz = static_cast<int>((hi.z - lo.z) / pitch);
  std::vector<Ball> balls;
  for (int k = 0; static_cast<int>(balls.size()) < n; ++k) {
    const int ix = k % nx, iz = (k / nx) % nz, iy = k / (nx * nz);
    Ball b;
    b.r = rmin + (rmax - rmin) * u(rng);
    const real slack = 0.5 * pitch - b.r;
    b.x = {lo.x + (ix + 0.5) * pitch + slack * (2 * u(rng) - 1), lo.y + (iy + 0.5) * pitch,
           lo.z + (iz + 0.5) * pitch + slack * (2 * u(rng) - 1)};
    if (b.x.y + rmax > hi.y) throw std::invalid_argument("lattice_bed: the particles do not fit below hi.y");
    b.v = {jitter_speed * (2 * u(rng) - 1), jitter_speed * (2 * u(rng) - 1), jitter_speed * (2 * u(rng) - 1)};
    b.w = {0, 0, 0};
    balls.push_back(b);
  }
  return balls;
}

//! Lets a loose bed collapse under gravity on Serial, so that a test starts full of contacts.
inline HostParticles collapsed(const EngineConfig& c, const HostParticles& loose, std::int64_t steps) {
  Simulation<Kokkos::Serial> pre(c, loose);
  pre.advance(steps);
  return pre.host_state();
}

//! A small stirred box: 0.1 x 0.3 x 0.1 m (open top) and a 0.02 x 0.03 m bar on the floor that
//! moves 0.05 m at 0.5 m/s (half a skin in 100 steps), for tests of a bed the bar keeps moving.
inline EngineConfig small_stirred_box() {
  EngineConfig c = paper_config();
  box_walls(c, {0, 0, 0}, {0.1, 0.3, 0.1});
  c.has_bar = true;
  c.bar.size = {0.02, 0.03, 0.1};
  c.bar.origin = {0.02, 0, 0};
  c.bar.stroke = 0.05;
  c.bar.period = 0.2;
  return c;
}

//! 300 particles (radii 4-8 mm) of a loose lattice collapsed in small_stirred_box() for `steps`.
inline HostParticles small_stirred_bed(const EngineConfig& c, unsigned seed, std::int64_t steps) {
  return collapsed(c, make_store(lattice_bed(300, 0.004, 0.008, {0, 0.032, 0}, {0.1, 0.3, 0.1}, seed, 0.5), 700),
                   steps);
}

//! Host state sorted by gid, as flat vectors, for exact comparisons.
struct Flat {
  std::vector<real> x, v, w, d2x, d1w, wall;
  bool operator==(const Flat& o) const {
    return x == o.x && v == o.v && w == o.w && d2x == o.d2x && d1w == o.d1w && wall == o.wall;
  }
};

//! Total mechanical energy of a frictionless Hooke bed: kinetic, rotational, gravitational and
//! the elastic energy of pairs and walls (brute force over all pairs).
inline real mechanical_energy(const HostParticles& s, const EngineConfig& c) {
  real e = 0;
  for (int i = 0; i < s.size(); ++i) {
    e += 0.5 * s.mass(i) * norm2(load(s.v, i)) + 0.5 * s.inertia(i) * norm2(load(s.w, i));
    e -= s.mass(i) * dot(c.gravity, load(s.x, i));
    for (int k = 0; k < kPlaneSlots; ++k) {
      if (!c.planes.active[k]) continue;
      const real h = s.radius(i) - c.planes.distance(k, load(s.x, i));
      if (h > 0) e += 0.5 * c.wall.kn * s.radius(i) * h * h;
    }
    for (int j = i + 1; j < s.size(); ++j) {
      const real h = s.radius(i) + s.radius(j) - std::sqrt(norm2(load(s.x, i) - load(s.x, j)));
      if (h > 0) e += 0.5 * c.particle.kn * reduced(s.radius(i), s.radius(j)) * h * h;
    }
  }
  return e;
}

inline Flat flatten(const HostParticles& s) {
  const int n = s.size();
  std::vector<int> row(n);
  for (int i = 0; i < n; ++i) row[s.gid(i)] = i;
  Flat f;
  for (int g = 0; g < n; ++g) {
    const int i = row[g];
    for (int d = 0; d < 3; ++d) {
      f.x.push_back(s.x(i, d));
      f.v.push_back(s.v(i, d));
      f.w.push_back(s.w(i, d));
      f.d2x.push_back(s.d2x(i, d));
      f.d1w.push_back(s.d1w(i, d));
      for (int k = 0; k < kWallSlots; ++k) f.wall.push_back(s.wall_history(i, k, d));
    }
  }
  return f;
}

}  // namespace granmix::test
