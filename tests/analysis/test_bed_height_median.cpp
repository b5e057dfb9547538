// H_PB is the median of the column heights: one particle thrown up above the bed does not
// lift it, a bed surface that really rises does.
#include "analysis/segregation.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace {

using namespace granmix::analysis;

// A flat bed of 5 x 5 columns of edge 0.02 on the footprint [0, 0.1]^2 (x, z): one sphere of
// r = 0.01 on the floor in each column (top 0.02), and one in column (2, 2) at centre height
// `lifted` (top lifted + 0.01).
struct FlatBed {
  std::vector<double> x, r;
  explicit FlatBed(double lifted) {
    for (int i = 0; i < 5; ++i)
      for (int k = 0; k < 5; ++k) {
        const bool centre = i == 2 && k == 2;
        x.insert(x.end(), {0.01 + 0.02 * i, centre ? lifted : 0.01, 0.01 + 0.02 * k});
        r.push_back(0.01);
      }
  }
};

BedFootprint footprint() {
  BedFootprint f;
  f.up_axis = 1;
  f.floor = 0;
  f.lo = {0, 0};
  f.hi = {0.1, 0.1};
  f.column = 0.02;
  return f;
}

TEST(BedHeightMedian, OneParticleThrownUpDoesNotLiftTheBed) {
  EXPECT_EQ(bed_height(FlatBed(0.01).x, FlatBed(0.01).r, footprint()), 0.02);
  // Thrown 0.3 m up: its column reads 0.31 m; the mean of the 25 columns would be 0.0316 m.
  const FlatBed thrown(0.3);
  EXPECT_EQ(bed_height(thrown.x, thrown.r, footprint()), 0.02);
}

TEST(BedHeightMedian, ARisingSurfaceLiftsIt) {
  // Every column one sphere higher (a second layer on top): H_PB follows, 0.04.
  FlatBed b(0.01);
  const std::size_t n = b.r.size();
  for (std::size_t i = 0; i < n; ++i) {
    b.x.insert(b.x.end(), {b.x[3 * i], 0.03, b.x[3 * i + 2]});
    b.r.push_back(0.01);
  }
  EXPECT_NEAR(bed_height(b.x, b.r, footprint()), 0.04, 1e-15);
}

TEST(Median, OddEvenAndEmpty) {
  EXPECT_EQ(median({3, 1, 2}), 2.0);
  EXPECT_EQ(median({4, 1, 3, 2}), 2.5);
  EXPECT_EQ(median({5}), 5.0);
  EXPECT_EQ(median({}), 0.0);
}

}  // namespace
