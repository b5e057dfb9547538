// V_i and Pi: the cell list against an O(N^2) reference, and analytic velocity fields.
#include "analysis/mixing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

namespace {

using granmix::analysis::local_mean_velocity;
using granmix::analysis::mixing_parameters;
using granmix::analysis::MixingParameters;

//! The definition, literally: every j with |x_j - x_i| <= rv, i included, in index order.
std::vector<double> brute_force_mean(const std::vector<double>& x, const std::vector<double>& v, double rv) {
  const std::size_t n = x.size() / 3;
  std::vector<double> mean(3 * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    double sum[3] = {0, 0, 0};
    int count = 0;
    for (std::size_t j = 0; j < n; ++j) {
      const double dx = x[3 * j] - x[3 * i], dy = x[3 * j + 1] - x[3 * i + 1], dz = x[3 * j + 2] - x[3 * i + 2];
      if (dx * dx + dy * dy + dz * dz <= rv * rv) {
        for (int k = 0; k < 3; ++k) sum[k] += v[3 * j + k];
        ++count;
      }
    }
    for (int k = 0; k < 3; ++k) mean[3 * i + k] = sum[k] / count;
  }
  return mean;
}

MixingParameters brute_force_pi(const std::vector<double>& x, const std::vector<double>& v, double rv) {
  const std::vector<double> mean = brute_force_mean(x, v, rv);
  const std::size_t n = x.size() / 3;
  double ms[3] = {0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) ms[k] += std::pow(v[3 * i + k] - mean[3 * i + k], 2) / n;
  }
  return {std::sqrt(ms[0]), std::sqrt(ms[1]), std::sqrt(ms[2]), std::sqrt(ms[0] + ms[1] + ms[2])};
}

struct State {
  std::vector<double> x, v;
};

//! Random particles in [0, L]^3 (corners pinned so the grid spans exactly [0, L]), plus
//! particles on and within round-off of the planes k * L / cells (the cell borders when the
//! grid has `cells` cells of edge L / cells >= rv per axis) and pairs exactly rv apart,
//! where a cell list that looks one cell too short or misplaces a border particle would differ.
State random_state(unsigned seed, std::size_t n, double L, double rv, int cells = 1) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> pos(0, L), vel(-1, 1);
  State s;
  auto add = [&](double a, double b, double c) {
    s.x.insert(s.x.end(), {a, b, c});
    s.v.insert(s.v.end(), {vel(rng), vel(rng), vel(rng)});
  };
  add(0, 0, 0);
  add(L, L, L);
  for (std::size_t i = 0; i < n; ++i) add(pos(rng), pos(rng), pos(rng));
  for (int c = 1; c < cells; ++c) {
    const double plane = c * L / cells;
    for (double eps : {-1e-12, -1e-15, 0.0, 1e-15, 1e-12}) {
      const double a = pos(rng), b = pos(rng);
      add(plane + eps, a, b);
      add(a, plane + eps, b);
      add(b, a, plane + eps);
    }
  }
  for (int i = 0; i < 20; ++i) {
    const double a = pos(rng) * 0.5, b = pos(rng), c = pos(rng);
    add(a, b, c);
    add(a + rv, b, c);
    add(a, b, std::min(L, c + rv));
  }
  return s;
}

void expect_near_all(const std::vector<double>& got, const std::vector<double>& want, double scale) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    ASSERT_NEAR(got[i], want[i], 1e-12 * scale) << "component " << i;
  }
}

TEST(LocalMeanVelocity, MatchesBruteForceOnRandomStates) {
  for (unsigned seed : {1u, 2u, 3u, 42u, 2024u}) {
    SCOPED_TRACE(seed);
    // L a hair over 5 rv: 5 cells of edge just above rv per axis.
    const double rv = 0.03, L = 5 * rv * (1 + 1e-7);
    const State s = random_state(seed, 600, L, rv, 5);
    expect_near_all(local_mean_velocity(s.x, s.v, rv), brute_force_mean(s.x, s.v, rv), 1.0);
    const MixingParameters got = mixing_parameters(s.x, s.v, rv), want = brute_force_pi(s.x, s.v, rv);
    EXPECT_NEAR(got.Pi_x, want.Pi_x, 1e-12 * want.Pi_x);
    EXPECT_NEAR(got.Pi_y, want.Pi_y, 1e-12 * want.Pi_y);
    EXPECT_NEAR(got.Pi_z, want.Pi_z, 1e-12 * want.Pi_z);
    EXPECT_NEAR(got.Pi, want.Pi, 1e-12 * want.Pi);
    EXPECT_GT(got.Pi, 0.1);  // random velocities: far from a trivial zero
  }
}

TEST(LocalMeanVelocity, MatchesBruteForceForOddGrids) {
  // rv larger than the box (one cell), a flat bed (one cell thick), and a stray particle far
  // away (the grid is coarsened rather than made huge).
  State s = random_state(7, 200, 0.1, 0.03, 3);
  expect_near_all(local_mean_velocity(s.x, s.v, 0.5), brute_force_mean(s.x, s.v, 0.5), 1.0);
  State flat = s;
  for (std::size_t i = 0; i < flat.x.size(); i += 3) flat.x[i + 1] = 0.01;
  expect_near_all(local_mean_velocity(flat.x, flat.v, 0.03), brute_force_mean(flat.x, flat.v, 0.03), 1.0);
  s.x.insert(s.x.end(), {1e4, -1e4, 3e3});
  s.v.insert(s.v.end(), {0.5, 0.5, 0.5});
  expect_near_all(local_mean_velocity(s.x, s.v, 0.03), brute_force_mean(s.x, s.v, 0.03), 1.0);
}

TEST(LocalMeanVelocity, IsolatedParticleIsItsOwnMean) {
  const std::vector<double> x = {0, 0, 0, 1, 0, 0}, v = {1, 2, 3, -4, 5, -6};
  EXPECT_EQ(local_mean_velocity(x, v, 0.5), v);
  // Exactly rv apart counts (<=): both see the mean of the two.
  const std::vector<double> both = local_mean_velocity(x, v, 1.0);
  for (int k = 0; k < 3; ++k) {
    EXPECT_DOUBLE_EQ(both[k], 0.5 * (v[k] + v[3 + k]));
    EXPECT_DOUBLE_EQ(both[3 + k], both[k]);
  }
}

TEST(LocalMeanVelocity, FarApartParticlesAtTheEdgesOfTheDoubles) {
  // Positions at +-1e308 make the bounding box's extent overflow to inf, and +-1e300 makes
  // the cell coordinates far beyond the int range: every particle is still its own mean.
  for (const double far : {1e308, 1e300, 1.7e308}) {
    const std::vector<double> x = {-far, 0.0, 0.0, far, 0.0, 0.0, 0.0, -far, far, 0.0, 0.0, 0.0};
    const std::vector<double> v = {1.0, 2.0, 3.0, -1.0, -2.0, -3.0, 0.5, 0.5, 0.5, 0.25, 0.0, 0.0};
    const std::vector<double> mean = local_mean_velocity(x, v, 0.03);
    EXPECT_EQ(mean, brute_force_mean(x, v, 0.03)) << far;
    EXPECT_EQ(mean, v) << far;
  }
}

TEST(LocalMeanVelocity, RejectsBadInput) {
  const std::vector<double> x = {0, 0, 0}, v = {1, 2, 3};
  EXPECT_THROW(local_mean_velocity(x, {1, 2}, 0.1), std::invalid_argument);
  EXPECT_THROW(local_mean_velocity({0, 0}, {1, 2}, 0.1), std::invalid_argument);
  EXPECT_THROW(local_mean_velocity(x, v, 0.0), std::invalid_argument);
  EXPECT_THROW(local_mean_velocity({0, NAN, 0}, v, 0.1), std::invalid_argument);
  EXPECT_THROW(mixing_parameters({}, {}, 0.1), std::invalid_argument);
}

TEST(MixingParameters, UniformVelocityGivesZero) {
  State s = random_state(5, 400, 0.12, 0.03);
  const double u[3] = {0.3, -1.7, 2.5};
  for (std::size_t i = 0; i < s.v.size(); ++i) s.v[i] = u[i % 3];
  const MixingParameters p = mixing_parameters(s.x, s.v, 0.03);
  // Only the round-off of summing a few dozen equal values and dividing remains.
  EXPECT_LT(p.Pi, 1e-14 * 3.1);
}

// Rigid rotation v = u + w x (x - c) on an n x n x n simple cubic lattice of spacing a, with
// a <= R_V < a sqrt(2): the neighbours of a particle are itself and its (up to 6) face
// neighbours. V_i is linear in v, so V_i = u + w x (xbar_i - c) with xbar_i the mean position
// of those neighbours, and v'_i = w x d_i with d_i = x_i - xbar_i: u and c drop out.
//   Interior particle: the neighbours are symmetric, d = 0.
//   On one face (say x = min): 5 neighbours + itself, the offsets sum to +a e_x: d = -a/6 e_x.
//   On an edge (two faces): 4 + 1, d = -a (e_x + e_y) / 5.  On a corner: 3 + 1, d = -a (...)/4.
// With w = omega e_z, v' = omega (-d_y, d_x, 0): Pi_z = 0 and Pi_y^2 = omega^2 sum d_x^2 / N.
// d_x != 0 only on the two x faces; on each, (n-2)^2 particles lie on no other face
// (|d_x| = a/6), 4 (n-2) on one more (a/5), 4 on two more (a/4). Hence
//   Pi_x = Pi_y = omega a sqrt( 2 [(n-2)^2/36 + 4(n-2)/25 + 4/16] / n^3 ),  Pi = sqrt(2) Pi_x.
double rotation_pi_x(int n, double a, double omega) {
  const double m = n - 2;
  return omega * a * std::sqrt(2 * (m * m / 36 + 4 * m / 25 + 4.0 / 16) / (double(n) * n * n));
}

State rotating_lattice(int n, double a, double omega, const double c[3], const double u[3]) {
  State s;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const double p[3] = {0.1 + i * a, 0.2 + j * a, 0.3 + k * a};
        s.x.insert(s.x.end(), {p[0], p[1], p[2]});
        s.v.insert(s.v.end(), {u[0] - omega * (p[1] - c[1]), u[1] + omega * (p[0] - c[0]), u[2]});
      }
  return s;
}

TEST(MixingParameters, RigidRotationMatchesLatticeFormula) {
  const double a = 0.01, omega = 2.5;
  for (int n : {3, 5, 8}) {
    SCOPED_TRACE(n);
    const double centre = (n - 1) * a / 2;
    const double through_centre[3] = {0.1 + centre, 0.2 + centre, 0.3 + centre}, still[3] = {0, 0, 0};
    const double elsewhere[3] = {-1, 0.5, 2}, drift[3] = {0.4, -0.2, 0.7};
    const double want = rotation_pi_x(n, a, omega);
    for (const auto& [c, u] : {std::pair{through_centre, still}, std::pair{elsewhere, drift}}) {
      const State s = rotating_lattice(n, a, omega, c, u);
      const MixingParameters p = mixing_parameters(s.x, s.v, 1.2 * a);
      EXPECT_NEAR(p.Pi_x, want, 1e-12 * want);
      EXPECT_NEAR(p.Pi_y, want, 1e-12 * want);
      EXPECT_NEAR(p.Pi_z, 0.0, 1e-12 * want);
      EXPECT_NEAR(p.Pi, std::sqrt(2.0) * want, 1e-12 * want);
    }
  }
}

}  // namespace
