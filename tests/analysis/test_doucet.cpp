// Doucet's eigenvalue method: the radius and the initial-position correlations on hand-built
// beds with known answers, a direct computation written here from the definition (long double
// sums, the eigenvalue by power iteration), and the storage order.
#include "analysis/doucet.hpp"

#include "mixing_configurations.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <numeric>
#include <random>
#include <stdexcept>
#include <vector>

namespace {

using namespace granmix::analysis;
using granmix::test::Bed;

TEST(Doucet, ABedLayeredInHeightGivesTheLayersCorrelation) {
  // Two radii, L lattice planes of each: corr(r, y)^2 = 3 L^2 / (4 L^2 - 1), and by symmetry r
  // does not correlate with x or z.
  const int L = 4;
  Bed b = granmix::test::lattice(6, 2 * L, 6, 0.1);
  for (std::size_t i = 0; i < b.size(); ++i) b.r[i] = b.x[3 * i + 1] < L * 0.1 ? 0.01 : 0.02;
  const DoucetIndex d = doucet_radius(b.x, b.r, b.id);
  EXPECT_NEAR(d.lambda, 3.0 * L * L / (4.0 * L * L - 1), 1e-12);
  EXPECT_NEAR(d.direction[0], 0.0, 1e-12);
  EXPECT_NEAR(d.direction[1], 1.0, 1e-12);  // +y: the large particles above
  EXPECT_NEAR(d.direction[2], 0.0, 1e-12);
}

TEST(Doucet, AMixtureLayeredOnlyInXShowsInTheDirection) {
  Bed b = granmix::test::lattice(12, 12, 12, 1.0 / 12);
  granmix::test::layer_radii(b, 0, 0.5);  // small at low x, large at high x, polydisperse in each
  const DoucetIndex d = doucet_radius(b.x, b.r, b.id);
  EXPECT_GT(d.lambda, 0.5);
  EXPECT_GT(d.direction[0], 0.999);
  EXPECT_NEAR(std::hypot(d.direction[0], d.direction[1], d.direction[2]), 1.0, 1e-12);
  // Large at low x: the direction turns round.
  for (double& r : b.r) r = 0.034 - r;
  EXPECT_LT(doucet_radius(b.x, b.r, b.id).direction[0], -0.999);
}

TEST(Doucet, ARandomMixtureGivesNearlyZero) {
  // Over random arrangements each squared correlation has mean 1 / (N - 1) exactly: lambda =
  // |c|^2 has mean 3 / (N - 1).
  Bed b = granmix::test::lattice(10, 10, 10, 0.1);
  granmix::test::layer_radii(b, 1, 0.5);
  std::mt19937_64 rng(5);
  std::vector<double> values;
  for (int s = 0; s < 300; ++s) {
    granmix::test::shuffle_radii(b, rng);
    values.push_back(doucet_radius(b.x, b.r, b.id).lambda);
  }
  const auto s = granmix::test::spread_of(values);
  EXPECT_NEAR(s.mean, 3.0 / 999, 4 * s.sd / std::sqrt(300.0));
}

TEST(Doucet, ThePositionCorrelationFallsFromOneAsTheBedMixes) {
  const Bed b = granmix::test::lattice(10, 10, 10, 0.1);
  const PositionReference ref = make_position_reference(b.x, b.id);
  // At the reference: the lattice's coordinates do not correlate among themselves, so C = I.
  EXPECT_NEAR(doucet_position(b.x, b.id, ref).lambda, 1.0, 1e-12);
  // Mixed in y and z only (positions exchanged within each x plane): x stays remembered.
  std::mt19937_64 rng(9);
  Bed yz = b;
  for (int plane = 0; plane < 10; ++plane) {
    std::vector<std::size_t> in;
    for (std::size_t i = 0; i < b.size(); ++i)
      if (static_cast<int>(std::floor(b.x[3 * i] * 10)) == plane) in.push_back(i);
    std::vector<std::size_t> to = in;
    std::shuffle(to.begin(), to.end(), rng);
    for (std::size_t m = 0; m < in.size(); ++m)
      for (int k = 0; k < 3; ++k) yz.x[3 * in[m] + k] = b.x[3 * to[m] + k];
  }
  const DoucetIndex d = doucet_position(yz.x, yz.id, ref);
  EXPECT_GT(d.lambda, 0.99);
  EXPECT_GT(d.direction[0], 0.999);
  // Fully mixed: every position dealt out again.
  Bed all = b;
  std::vector<std::size_t> to(b.size());
  std::iota(to.begin(), to.end(), std::size_t{0});
  std::shuffle(to.begin(), to.end(), rng);
  for (std::size_t i = 0; i < b.size(); ++i)
    for (int k = 0; k < 3; ++k) all.x[3 * i + k] = b.x[3 * to[i] + k];
  EXPECT_LT(doucet_position(all.x, all.id, ref).lambda, 20.0 / 1000);
}

//! The definition directly: Pearson correlations from one-pass long double sums, the largest
//! eigenvalue of C C^T and its vector by power iteration.
struct Direct {
  double lambda;
  std::array<double, 3> direction;
};
Direct direct(const std::vector<double>& property, int m, const Bed& b) {
  const long double n = static_cast<long double>(b.size());
  std::vector<std::array<long double, 3>> c(static_cast<std::size_t>(m));
  for (int a = 0; a < m; ++a) {
    long double sp = 0, spp = 0;
    for (std::size_t i = 0; i < b.size(); ++i) {
      sp += property[i * m + a];
      spp += static_cast<long double>(property[i * m + a]) * property[i * m + a];
    }
    for (int k = 0; k < 3; ++k) {
      long double sx = 0, sxx = 0, spx = 0;
      for (std::size_t i = 0; i < b.size(); ++i) {
        const long double x = b.x[3 * i + k], p = property[i * m + a];
        sx += x;
        sxx += x * x;
        spx += p * x;
      }
      c[a][k] = (spx - sp * sx / n) / std::sqrt((spp - sp * sp / n) * (sxx - sx * sx / n));
    }
  }
  long double mm[3][3] = {};
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      for (int k = 0; k < 3; ++k) mm[i][j] += c[i][k] * c[j][k];
  if (m == 1) {
    const long double norm = std::sqrt(mm[0][0]);
    return {static_cast<double>(mm[0][0]),
            {static_cast<double>(c[0][0] / norm), static_cast<double>(c[0][1] / norm),
             static_cast<double>(c[0][2] / norm)}};
  }
  long double v[3] = {1, 0.5, 0.25}, lambda = 0;
  for (int it = 0; it < 2000; ++it) {
    long double w[3] = {};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) w[i] += mm[i][j] * v[j];
    lambda = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    for (int i = 0; i < 3; ++i) v[i] = w[i] / lambda;
  }
  int largest = 0;
  for (int i = 1; i < 3; ++i)
    if (std::fabs(v[i]) > std::fabs(v[largest])) largest = i;
  const long double sign = v[largest] < 0 ? -1 : 1;
  return {static_cast<double>(lambda),
          {static_cast<double>(sign * v[0]), static_cast<double>(sign * v[1]), static_cast<double>(sign * v[2])}};
}

//! A polydisperse bed with a size gradient and a partly mixed later state.
struct Pair {
  Bed t0, t;
};
Pair moved_bed(unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1), radius(0.005, 0.015);
  Pair p;
  for (int i = 0; i < 800; ++i) {
    const double y = 0.4 * u(rng);
    p.t0.add(0.2 * u(rng), y, 0.2 * u(rng), 0.005 + 0.01 * (0.5 * u(rng) + 0.5 * y / 0.4));
  }
  p.t = p.t0;
  for (std::size_t i = 0; i < p.t.size(); ++i) {
    p.t.x[3 * i] += 0.05 * std::sin(20 * p.t0.x[3 * i + 1]) + 0.02 * u(rng);
    p.t.x[3 * i + 1] = 0.7 * p.t.x[3 * i + 1] + 0.12 * u(rng);
    p.t.x[3 * i + 2] += 0.03 * u(rng);
  }
  return p;
}

TEST(Doucet, MatchesADirectComputation) {
  const Pair p = moved_bed(21);
  const DoucetIndex radius = doucet_radius(p.t.x, p.t.r, p.t.id);
  const Direct want_radius = direct(p.t.r, 1, p.t);
  EXPECT_NEAR(radius.lambda, want_radius.lambda, 1e-12);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(radius.direction[k], want_radius.direction[k], 1e-10) << k;
  const DoucetIndex position = doucet_position(p.t.x, p.t.id, make_position_reference(p.t0.x, p.t0.id));
  const Direct want_position = direct(p.t0.x, 3, p.t);
  EXPECT_NEAR(position.lambda, want_position.lambda, 1e-12);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(position.direction[k], want_position.direction[k], 1e-9) << k;
}

TEST(Doucet, TheSameBedInAnotherStorageOrderGivesBitwiseTheSameValue) {
  const Pair p = moved_bed(31);
  const Bed q = granmix::test::permuted(p.t, 3), q0 = granmix::test::permuted(p.t0, 4);
  const DoucetIndex a = doucet_radius(p.t.x, p.t.r, p.t.id), c = doucet_radius(q.x, q.r, q.id);
  EXPECT_EQ(std::memcmp(&a, &c, sizeof a), 0);
  const DoucetIndex e = doucet_position(p.t.x, p.t.id, make_position_reference(p.t0.x, p.t0.id));
  const DoucetIndex f = doucet_position(q.x, q.id, make_position_reference(q0.x, q0.id));
  EXPECT_EQ(std::memcmp(&e, &f, sizeof e), 0);
}

TEST(Doucet, UndefinedWithoutAPropertyOrItsReference) {
  Bed b = granmix::test::lattice(4, 4, 4, 0.25);
  for (double& r : b.r) r = 0.01;  // monodisperse: no radius to correlate
  EXPECT_TRUE(std::isnan(doucet_radius(b.x, b.r, b.id).lambda));
  const PositionReference ref = make_position_reference(b.x, b.id);
  Bed fewer = b;
  fewer.x.resize(fewer.x.size() - 3);
  fewer.r.pop_back();
  fewer.id.pop_back();
  EXPECT_TRUE(std::isnan(doucet_position(fewer.x, fewer.id, ref).lambda));
  Bed other = b;
  other.id.back() = 1000;
  EXPECT_TRUE(std::isnan(doucet_position(other.x, other.id, ref).lambda));
  // A flat bed (z the same for all): z correlates with nothing, the rest still counts.
  Bed flat = granmix::test::lattice(6, 6, 1, 0.1);
  granmix::test::layer_radii(flat, 1, 0.3);
  const DoucetIndex d = doucet_radius(flat.x, flat.r, flat.id);
  EXPECT_EQ(d.direction[2], 0.0);
  EXPECT_GT(d.direction[1], 0.9);
  Bed twice = b;
  twice.id[1] = twice.id[0];
  EXPECT_THROW(doucet_radius(twice.x, twice.r, twice.id), std::invalid_argument);
}

}  // namespace
