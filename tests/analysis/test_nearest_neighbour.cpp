// The nearest-neighbour mixing index: the segregated and the random value on hand-built beds,
// an all-pairs search written here from the definition, and the storage order.
#include "analysis/nearest_neighbour.hpp"

#include "mixing_configurations.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

namespace {

using namespace granmix::analysis;
using granmix::test::Bed;

RadiusClasses layer_y_classes() { return radius_classes(0.010, 0.024, 0.2); }

TEST(NearestNeighbour, SeparatedLayersGiveZero) {
  // Small below, large above, the layers further apart than any particle's 12 neighbours reach.
  Bed b = granmix::test::lattice(10, 10, 10, 0.1);
  granmix::test::layer_radii(b, 1, 0.5);
  for (std::size_t i = 0; i < b.size(); ++i)
    if (b.x[3 * i + 1] > 0.5) b.x[3 * i + 1] += 10;
  for (const ClassSplit split : {ClassSplit::median, ClassSplit::y_classes})
    EXPECT_EQ(nearest_neighbour_index(b.x, b.id, size_classes(b.r, split, layer_y_classes()), 12), 0.0);
}

TEST(NearestNeighbour, ARandomMixtureGivesOne) {
  // The mean of f_i over random arrangements is the normalisation, exactly (nearest_neighbour.hpp).
  Bed b = granmix::test::lattice(10, 10, 10, 0.1);
  granmix::test::layer_radii(b, 1, 0.5);
  std::mt19937_64 rng(3);
  std::vector<double> values;
  for (int s = 0; s < 200; ++s) {
    granmix::test::shuffle_radii(b, rng);
    values.push_back(nearest_neighbour_index(b.x, b.id, size_classes(b.r, ClassSplit::median, layer_y_classes()), 12));
  }
  const auto s = granmix::test::spread_of(values);
  EXPECT_NEAR(s.mean, 1.0, 4 * s.sd / std::sqrt(200.0));
  EXPECT_GT(s.sd, 0.0);
  EXPECT_LT(s.sd, 0.05);
}

//! The definition over all pairs: for each particle of the two classes every other one by
//! (squared distance, id), the first k, the other class counted.
double all_pairs(const Bed& b, const std::vector<SizeClass>& cls, int k) {
  std::vector<std::size_t> members;
  for (std::size_t i = 0; i < b.size(); ++i)
    if (cls[i] != SizeClass::neither) members.push_back(i);
  double small = 0, other = 0;
  for (std::size_t i : members) {
    if (cls[i] == SizeClass::small) ++small;
    std::vector<std::pair<double, std::int64_t>> d;
    std::vector<SizeClass> of;
    for (std::size_t j : members) {
      if (j == i) continue;
      const double dx = b.x[3 * j] - b.x[3 * i], dy = b.x[3 * j + 1] - b.x[3 * i + 1],
                   dz = b.x[3 * j + 2] - b.x[3 * i + 2];
      d.emplace_back(dx * dx + dy * dy + dz * dz, b.id[j]);
    }
    std::sort(d.begin(), d.end());
    for (int m = 0; m < k; ++m) {
      const auto j = std::find(b.id.begin(), b.id.end(), d[static_cast<std::size_t>(m)].second) - b.id.begin();
      if (cls[static_cast<std::size_t>(j)] != cls[i]) ++other;
    }
  }
  const double n = static_cast<double>(members.size());
  return (other / (k * n)) / (2 * small * (n - small) / (n * (n - 1)));
}

//! A polydisperse bed: random centres, a lattice block (many equal distances: ties at the k-th
//! neighbour), particles on the bounding box's faces and one stray far away (the search grid
//! coarsens for it).
Bed mixed_bed(unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1), radius(0.010, 0.024);
  Bed b;
  for (int i = 0; i < 500; ++i) b.add(0.3 * u(rng), 0.4 * u(rng), 0.3 * u(rng), radius(rng));
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 5; ++k) b.add(0.35 + 0.02 * i, 0.02 * j, 0.02 * k, radius(rng));
  for (int f = 0; f < 10; ++f) {
    b.add(0.0, 0.4 * u(rng), 0.3 * u(rng), radius(rng));
    b.add(0.3 * u(rng), 0.4, 0.3 * u(rng), radius(rng));
  }
  b.add(30.0, 0.1, 0.1, radius(rng));
  return b;
}

TEST(NearestNeighbour, MatchesAllPairs) {
  const Bed b = mixed_bed(13);
  for (const ClassSplit split : {ClassSplit::median, ClassSplit::y_classes}) {
    const auto classes = size_classes(b.r, split, layer_y_classes());
    for (const int k : {1, 6, 12, 40}) {
      const double got = nearest_neighbour_index(b.x, b.id, classes, k), want = all_pairs(b, classes, k);
      EXPECT_NEAR(got, want, 1e-12) << "k = " << k << (split == ClassSplit::median ? ", median" : ", y_classes");
    }
  }
  // A dense cluster beside a sparse cloud: the search grid's cells, sized for the mean density,
  // hold a sparse particle's first candidates while nearer ones lie outside its block.
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> u(0, 1), radius(0.010, 0.024);
  Bed clustered;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 10; ++k) clustered.add(0.01 * i, 0.01 * j, 0.01 * k, radius(rng));
  for (int i = 0; i < 200; ++i) clustered.add(2 * u(rng), 2 * u(rng), 2 * u(rng), radius(rng));
  const auto mixed = size_classes(clustered.r, ClassSplit::median, layer_y_classes());
  for (const int k : {6, 12, 40})
    EXPECT_NEAR(nearest_neighbour_index(clustered.x, clustered.id, mixed, k), all_pairs(clustered, mixed, k), 1e-12)
        << "clustered, k = " << k;
  // A layered bed without a gap: only the particles at the interface see the other class.
  Bed layered = granmix::test::lattice(8, 8, 8, 0.125);
  granmix::test::layer_radii(layered, 1, 0.5);
  const auto classes = size_classes(layered.r, ClassSplit::median, layer_y_classes());
  const double interface = nearest_neighbour_index(layered.x, layered.id, classes, 12);
  EXPECT_NEAR(interface, all_pairs(layered, classes, 12), 1e-12);
  EXPECT_GT(interface, 0.0);
  EXPECT_LT(interface, 0.5);
}

TEST(NearestNeighbour, TheSameBedInAnotherStorageOrderGivesBitwiseTheSameValue) {
  const Bed b = mixed_bed(17), q = granmix::test::permuted(b, 23);
  const double a = nearest_neighbour_index(b.x, b.id, size_classes(b.r, ClassSplit::median, layer_y_classes()), 12);
  const double c = nearest_neighbour_index(q.x, q.id, size_classes(q.r, ClassSplit::median, layer_y_classes()), 12);
  EXPECT_EQ(std::memcmp(&a, &c, sizeof a), 0) << a << " " << c;
}

TEST(NearestNeighbour, UndefinedWhereTheMixtureIsNot) {
  Bed b = granmix::test::lattice(3, 3, 1, 0.1);
  granmix::test::layer_radii(b, 1, 0.15);
  const auto classes = size_classes(b.r, ClassSplit::median, layer_y_classes());
  EXPECT_TRUE(std::isnan(nearest_neighbour_index(b.x, b.id, classes, 9)));  // 9 particles: no 9 neighbours
  EXPECT_FALSE(std::isnan(nearest_neighbour_index(b.x, b.id, classes, 8)));
  const std::vector<SizeClass> one(b.size(), SizeClass::small);
  EXPECT_TRUE(std::isnan(nearest_neighbour_index(b.x, b.id, one, 2)));
  EXPECT_THROW(nearest_neighbour_index(b.x, b.id, classes, 0), std::invalid_argument);
  Bed twice = b;
  twice.id[2] = twice.id[1];
  EXPECT_THROW(nearest_neighbour_index(twice.x, twice.id, classes, 2), std::invalid_argument);
}

}  // namespace
