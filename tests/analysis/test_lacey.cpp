// Lacey's mixing index: the segregated and the random value on hand-built beds, the spread of a
// random mixture against the theory of the Lacey variance, a plain loop over the cells written
// here from the definition, and the storage order.
#include "analysis/lacey.hpp"

#include "mixing_configurations.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>
#include <vector>

namespace {

using namespace granmix::analysis;
using granmix::test::Bed;

LaceyParams unit_box(double cell, LaceyFraction fraction, std::int64_t min_count = 1) {
  LaceyParams p;
  p.lo = {0, 0, 0};
  p.hi = {1, 1, 1};
  p.cell = cell;
  p.fraction = fraction;
  p.min_count = min_count;
  return p;
}

RadiusClasses layer_y_classes() { return radius_classes(0.010, 0.024, 0.2); }

TEST(Lacey, ALayeredBedIsSegregated) {
  // Small particles in the lower half, large in the upper; the cells (4 per axis) never straddle
  // the interface, so every counted cell is pure: sigma^2 = sigma_0^2, M = 0.
  Bed b = granmix::test::lattice(8, 8, 8, 0.125);
  granmix::test::layer_radii(b, 1, 0.5);
  for (const ClassSplit split : {ClassSplit::median, ClassSplit::y_classes}) {
    const auto classes = size_classes(b.r, split, layer_y_classes());
    for (const LaceyFraction f : {LaceyFraction::volume, LaceyFraction::count}) {
      const LaceyIndex m = lacey_index(b.x, b.r, b.id, classes, unit_box(0.25, f));
      EXPECT_NEAR(m.M, 0.0, 1e-12);
      EXPECT_EQ(m.cells, 64u);
      EXPECT_NEAR(m.sigma2, m.p * (1 - m.p), 1e-15);
    }
  }
}

TEST(Lacey, ARandomMixtureMatchesTheLaceyVariance) {
  // The radii of a layered bed dealt out at random over the same 16^3 positions, 400 times. By
  // count, the cells' small fractions are hypergeometric: N sigma^2 / (p (1 - p)) is Pearson's
  // X^2 of the 2 x C table, whose mean over the shuffles is exactly (C - 1) N / (N - 1) and
  // whose variance is 2 (C - 1) for many particles per cell. So
  //   E[sigma^2] = p (1 - p) (C - 1) / (N - 1),  sd(M) = sqrt(2 (C - 1)) / (N (1 - 1/n)).
  Bed b = granmix::test::lattice(16, 16, 16, 1.0 / 16);
  granmix::test::layer_radii(b, 1, 0.5);
  std::mt19937_64 rng(29);
  std::vector<double> by_count, by_volume;
  for (int s = 0; s < 400; ++s) {
    granmix::test::shuffle_radii(b, rng);
    const auto classes = size_classes(b.r, ClassSplit::median, layer_y_classes());
    by_count.push_back(lacey_index(b.x, b.r, b.id, classes, unit_box(0.25, LaceyFraction::count)).M);
    by_volume.push_back(lacey_index(b.x, b.r, b.id, classes, unit_box(0.25, LaceyFraction::volume)).M);
  }
  const double N = 4096, C = 64, n = N / C, sigma0 = 0.25;
  const double expected = (sigma0 - sigma0 * (C - 1) / (N - 1)) / (sigma0 - sigma0 / n);
  const double sd = std::sqrt(2 * (C - 1)) / (N * (1 - 1 / n));
  const auto count = granmix::test::spread_of(by_count);
  EXPECT_NEAR(count.mean, expected, 4 * sd / std::sqrt(400.0)) << "mean M of a random mixture by count";
  EXPECT_NEAR(count.sd / sd, 1.0, 0.15) << "spread " << count.sd << " against the theory's " << sd;
  // By volume a cell's fraction is a ratio of sums of r^3: to first order in 1/n its variance
  // in a random mixture is g p (1 - p) / n, g = <v^2 (s - p)^2> / (p (1 - p) <v>^2) over the
  // particles (v = r^3, s = 1 for a small one), not sigma_R^2's p (1 - p) / n (lacey.hpp). Here
  // (equal counts, the large 8 times the volume of the small) g is about 0.4: M a little above 1.
  double sum_v = 0, sum_vs = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    const double v = std::pow(b.r[i], 3);
    sum_v += v;
    if (b.r[i] < 0.015) sum_vs += v;
  }
  const double p = sum_vs / sum_v, mean_v = sum_v / N;
  double g = 0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    const double v = std::pow(b.r[i], 3), s = b.r[i] < 0.015 ? 1 : 0;
    g += v * v * (s - p) * (s - p);
  }
  g /= N * p * (1 - p) * mean_v * mean_v;
  const double s0 = p * (1 - p), predicted = (s0 - g * s0 / n * (N - n) / (N - 1)) / (s0 - s0 / n);
  const auto volume = granmix::test::spread_of(by_volume);
  EXPECT_GT(volume.mean, 1.0);
  EXPECT_NEAR(volume.mean, predicted, 0.1 * (predicted - 1)) << "g = " << g;
}

//! The definition written out: the cells by plain loops, a particle in a cell when its centre
//! lies in [lo + i e, lo + (i + 1) e) on every axis, the last cell closed at the box's face.
LaceyIndex plain_lacey(const Bed& b, const std::vector<SizeClass>& cls, const LaceyParams& p) {
  int n[3];
  double e[3];
  for (int k = 0; k < 3; ++k) {
    n[k] = std::max(1, static_cast<int>(std::floor((p.hi[k] - p.lo[k]) / p.cell)));
    e[k] = (p.hi[k] - p.lo[k]) / n[k];
  }
  auto in = [&](double v, int k, int i) {
    return v >= p.lo[k] + i * e[k] && (v < p.lo[k] + (i + 1) * e[k] || (i == n[k] - 1 && v <= p.hi[k]));
  };
  std::vector<double> w, ws;
  double counted = 0;
  for (int iz = 0; iz < n[2]; ++iz)
    for (int iy = 0; iy < n[1]; ++iy)
      for (int ix = 0; ix < n[0]; ++ix) {
        double cw = 0, cs = 0;
        int members = 0;
        for (std::size_t i = 0; i < b.size(); ++i) {
          if (cls[i] == SizeClass::neither) continue;
          if (!in(b.x[3 * i], 0, ix) || !in(b.x[3 * i + 1], 1, iy) || !in(b.x[3 * i + 2], 2, iz)) continue;
          const double part = p.fraction == LaceyFraction::volume ? std::pow(b.r[i], 3) : 1.0;
          cw += part;
          if (cls[i] == SizeClass::small) cs += part;
          ++members;
        }
        if (members >= p.min_count) {
          w.push_back(cw);
          ws.push_back(cs);
          counted += members;
        }
      }
  LaceyIndex out{NAN, NAN, NAN, NAN, w.size(), static_cast<std::size_t>(counted)};
  double sw = 0, sws = 0;
  for (std::size_t c = 0; c < w.size(); ++c) {
    sw += w[c];
    sws += ws[c];
  }
  out.p = sws / sw;
  double var = 0;
  for (std::size_t c = 0; c < w.size(); ++c) var += w[c] * std::pow(ws[c] / w[c] - out.p, 2);
  out.sigma2 = var / sw;
  out.n = counted / static_cast<double>(w.size());
  const double s0 = out.p * (1 - out.p);
  out.M = (s0 - out.sigma2) / (s0 - s0 / out.n);
  return out;
}

//! The classes written out: the median of a sorted copy, or the <Y> classes' intervals.
std::vector<SizeClass> plain_classes(const std::vector<double>& r, bool median_split, double rmin, double rmax) {
  std::vector<double> sorted = r;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t n = sorted.size();
  const double median = n % 2 ? sorted[n / 2] : (sorted[n / 2 - 1] + sorted[n / 2]) / 2;
  std::vector<SizeClass> c;
  for (double x : r) {
    if (median_split)
      c.push_back(x <= median ? SizeClass::small : SizeClass::large);
    else
      c.push_back(x <= rmin + 0.2 * (rmax - rmin)   ? SizeClass::small
                  : x >= rmax - 0.2 * (rmax - rmin) ? SizeClass::large
                                                    : SizeClass::neither);
  }
  return c;
}

//! A polydisperse bed in the box [0, 0.25] x [0, 0.5] x [0, 0.25] (cells of 1/16 m for a
//! target of 0.06 m, faces exact in binary), with particles exactly on every cell face, on the
//! box's faces and in its corners, where a cell index one off would move a particle.
Bed faces_bed(unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1), radius(0.005, 0.015);
  Bed b;
  for (int i = 0; i < 1500; ++i) b.add(0.25 * u(rng), 0.5 * u(rng), 0.25 * u(rng), radius(rng));
  for (int f = 0; f <= 4; ++f) {
    for (int m = 0; m < 6; ++m) {
      b.add(f / 16.0, 0.5 * u(rng), 0.25 * u(rng), radius(rng));
      b.add(0.25 * u(rng), 0.5 * u(rng), f / 16.0, radius(rng));
    }
  }
  for (int f = 0; f <= 8; ++f)
    for (int m = 0; m < 6; ++m) b.add(0.25 * u(rng), f / 16.0, 0.25 * u(rng), radius(rng));
  for (double cx : {0.0, 0.25})
    for (double cy : {0.0, 0.5})
      for (double cz : {0.0, 0.25}) b.add(cx, cy, cz, radius(rng));
  return b;
}

TEST(Lacey, MatchesAPlainLoopOverTheCells) {
  const Bed b = faces_bed(7);
  for (const bool median_split : {true, false}) {
    const auto classes =
        size_classes(b.r, median_split ? ClassSplit::median : ClassSplit::y_classes, radius_classes(0.005, 0.015, 0.2));
    ASSERT_EQ(classes, plain_classes(b.r, median_split, 0.005, 0.015));
    for (const LaceyFraction f : {LaceyFraction::volume, LaceyFraction::count}) {
      for (const std::int64_t min_count : {1, 12}) {
        LaceyParams p;
        p.hi = {0.25, 0.5, 0.25};
        p.cell = 0.06;
        p.fraction = f;
        p.min_count = min_count;
        const LaceyIndex got = lacey_index(b.x, b.r, b.id, classes, p), want = plain_lacey(b, classes, p);
        const std::string what = std::string(median_split ? "median" : "y_classes") +
                                 (f == LaceyFraction::volume ? ", volume" : ", count") + ", min_count " +
                                 std::to_string(min_count);
        EXPECT_EQ(got.cells, want.cells) << what;
        EXPECT_EQ(got.counted, want.counted) << what;
        EXPECT_NEAR(got.M, want.M, 1e-12) << what;
        EXPECT_NEAR(got.p, want.p, 1e-12) << what;
        EXPECT_NEAR(got.sigma2, want.sigma2, 1e-12) << what;
        EXPECT_NEAR(got.n, want.n, 1e-12) << what;
        if (min_count > 1) {
          EXPECT_LT(got.cells, 128u) << what << ": the test should leave some cells out";
        }
      }
    }
  }
}

TEST(Lacey, TheSameBedInAnotherStorageOrderGivesBitwiseTheSameValue) {
  const Bed b = faces_bed(11), q = granmix::test::permuted(b, 5);
  LaceyParams p;
  p.hi = {0.25, 0.5, 0.25};
  p.cell = 0.06;
  for (const LaceyFraction f : {LaceyFraction::volume, LaceyFraction::count}) {
    p.fraction = f;
    const RadiusClasses y = radius_classes(0.005, 0.015, 0.2);
    const LaceyIndex a = lacey_index(b.x, b.r, b.id, size_classes(b.r, ClassSplit::median, y), p);
    const LaceyIndex c = lacey_index(q.x, q.r, q.id, size_classes(q.r, ClassSplit::median, y), p);
    EXPECT_EQ(std::memcmp(&a.M, &c.M, sizeof a.M), 0) << a.M << " " << c.M;
    EXPECT_EQ(std::memcmp(&a.sigma2, &c.sigma2, sizeof a.sigma2), 0);
  }
}

TEST(Lacey, UndefinedWhereTheMixtureIsNot) {
  Bed b = granmix::test::lattice(4, 4, 4, 0.25);
  granmix::test::layer_radii(b, 1, 2.0);  // every particle small
  const auto one_class = size_classes(b.r, ClassSplit::y_classes, layer_y_classes());
  EXPECT_TRUE(std::isnan(lacey_index(b.x, b.r, b.id, one_class, unit_box(0.5, LaceyFraction::volume)).M));
  granmix::test::layer_radii(b, 1, 0.5);
  const auto classes = size_classes(b.r, ClassSplit::median, layer_y_classes());
  const LaceyIndex none = lacey_index(b.x, b.r, b.id, classes, unit_box(0.5, LaceyFraction::volume, 100));
  EXPECT_EQ(none.cells, 0u);
  EXPECT_TRUE(std::isnan(none.M));
  // One particle per cell: n = 1, sigma_R^2 = sigma_0^2.
  EXPECT_TRUE(std::isnan(lacey_index(b.x, b.r, b.id, classes, unit_box(0.25, LaceyFraction::count)).M));
  Bed twice = b;
  twice.id[1] = twice.id[0];
  EXPECT_THROW(lacey_index(twice.x, twice.r, twice.id, classes, unit_box(0.5, LaceyFraction::count)),
               std::invalid_argument);
  EXPECT_THROW(lacey_index(b.x, b.r, b.id, classes, unit_box(0, LaceyFraction::count)), std::invalid_argument);
  EXPECT_THROW(lacey_index(b.x, b.r, b.id, classes, unit_box(0.5, LaceyFraction::count, 0)), std::invalid_argument);
}

}  // namespace
