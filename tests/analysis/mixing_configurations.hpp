#pragma once
// Hand-built particle configurations for the mixing-index tests: lattices, layered and shuffled
// beds, and the same configuration in another storage order.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

namespace granmix::test {

struct Bed {
  std::vector<double> x;  // 3 per particle
  std::vector<double> r;
  std::vector<std::int64_t> id;

  std::size_t size() const { return r.size(); }
  void add(double a, double b, double c, double radius) {
    x.insert(x.end(), {a, b, c});
    r.push_back(radius);
    id.push_back(static_cast<std::int64_t>(id.size()));
  }
};

//! An nx x ny x nz lattice of spacing h in [0, nx h] x [0, ny h] x [0, nz h], centres at the
//! middles (i + 1/2) h (dyadic for dyadic h, so a cell face never falls on a centre), radii 0.
inline Bed lattice(int nx, int ny, int nz, double h) {
  Bed b;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) b.add((i + 0.5) * h, (j + 0.5) * h, (k + 0.5) * h, 0.0);
  return b;
}

//! Radii that set the class by a coordinate: particles with x[axis] below `split` get a small
//! radius (spread in [0.010, 0.012)), the others a large one (in [0.020, 0.024)): polydisperse
//! within each class, every radius distinct, so the median split separates exactly these two.
inline void layer_radii(Bed& b, int axis, double split, unsigned seed = 1) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  for (std::size_t i = 0; i < b.size(); ++i)
    b.r[i] = b.x[3 * i + axis] < split ? 0.010 + 0.002 * u(rng) : 0.020 + 0.004 * u(rng);
}

//! The radii dealt out again over the same positions at random.
inline void shuffle_radii(Bed& b, std::mt19937_64& rng) { std::shuffle(b.r.begin(), b.r.end(), rng); }

//! The same particles (each with its id, position and radius) in another storage order.
inline Bed permuted(const Bed& b, unsigned seed) {
  std::vector<std::size_t> order(b.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::mt19937_64 rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  Bed out;
  for (std::size_t i : order) {
    out.x.insert(out.x.end(), {b.x[3 * i], b.x[3 * i + 1], b.x[3 * i + 2]});
    out.r.push_back(b.r[i]);
    out.id.push_back(b.id[i]);
  }
  return out;
}

//! Mean and sample standard deviation.
struct Spread {
  double mean = 0, sd = 0;
};
inline Spread spread_of(const std::vector<double>& v) {
  Spread s;
  for (double x : v) s.mean += x;
  s.mean /= static_cast<double>(v.size());
  for (double x : v) s.sd += (x - s.mean) * (x - s.mean);
  s.sd = std::sqrt(s.sd / static_cast<double>(v.size() - 1));
  return s;
}

}  // namespace granmix::test
