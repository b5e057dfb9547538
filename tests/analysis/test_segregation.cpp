// Radius classes, <y>, H_PB and <Y> on hand-built beds; parameters from a scene.
#include "analysis/segregation.hpp"
#include "analysis/state.hpp"

#include "scene/scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace {

using namespace granmix::analysis;

TEST(RadiusClasses, PaperRanges) {
  const RadiusClasses c = radius_classes(0.005, 0.015);
  EXPECT_DOUBLE_EQ(c.small[0], 0.005);
  EXPECT_DOUBLE_EQ(c.small[1], 0.007);
  EXPECT_DOUBLE_EQ(c.large[0], 0.013);
  EXPECT_DOUBLE_EQ(c.large[1], 0.015);
  EXPECT_THROW(radius_classes(0.01, 0.005), std::invalid_argument);
  EXPECT_THROW(radius_classes(0.005, 0.015, 0), std::invalid_argument);
}

TEST(MeanHeight, ClosedIntervalAndEmptyClass) {
  const std::vector<double> y = {1, 2, 3, 4}, r = {0.005, 0.007, 0.010, 0.015};
  EXPECT_DOUBLE_EQ(mean_height(y, r, 0.005, 0.007), 1.5);  // both ends included
  EXPECT_DOUBLE_EQ(mean_height(y, r, 0.013, 0.015), 4.0);
  EXPECT_DOUBLE_EQ(mean_height(y, r, 0, 1), 2.5);
  EXPECT_TRUE(std::isnan(mean_height(y, r, 0.011, 0.012)));
  EXPECT_THROW(mean_height(y, {0.005}, 0, 1), std::invalid_argument);
}

// A 2 x 2-column bed on the footprint [0, 0.06] (x) x [0, 0.06] (z), columns 0.03 wide
// (column target 0.029 gives floor(0.06 / 0.029) = 2 per axis). Bottom layer: a small
// particle (r = 0.005) resting on the floor (y = 0.005) in each column; top layer: a large one
// (r = 0.015) resting on it (y = 0.025) in three columns. Column tops: 0.04, 0.04, 0.04 and
// 0.01, so H_PB = their median, (0.04 + 0.04) / 2 = 0.04 (their mean would be 0.0325).
struct Bed {
  std::vector<double> x, v, r;
  void add(double px, double py, double pz, double radius) {
    x.insert(x.end(), {px, py, pz});
    v.insert(v.end(), {0, 0, 0});
    r.push_back(radius);
  }
};

Bed two_layer_bed() {
  Bed b;
  const double centres[4][2] = {{0.015, 0.015}, {0.045, 0.015}, {0.015, 0.045}, {0.045, 0.045}};
  for (const auto& c : centres) b.add(c[0], 0.005, c[1], 0.005);
  for (int k = 0; k < 3; ++k) b.add(centres[k][0], 0.025, centres[k][1], 0.015);
  return b;
}

BedFootprint footprint(double x_hi = 0.06) {
  BedFootprint f;
  f.up_axis = 1;
  f.floor = 0;
  f.lo = {0, 0};
  f.hi = {x_hi, 0.06};
  f.column = 0.029;
  return f;
}

TEST(BedHeight, TwoLayerBed) {
  const Bed b = two_layer_bed();
  EXPECT_NEAR(bed_height(b.x, b.r, footprint()), 0.04, 1e-15);
}

TEST(BedHeight, SkipsEmptyColumnsAndOutsideParticles) {
  Bed b = two_layer_bed();
  // A footprint 0.09 wide in x has 3 x 2 columns; the third x column stays empty and is
  // skipped, so H_PB is unchanged. A particle above the box's footprint is left out.
  b.add(0.2, 0.3, 0.03, 0.01);
  EXPECT_NEAR(bed_height(b.x, b.r, footprint(0.09)), 0.04, 1e-15);
  // Filling it with a low column enters the median: 0.01, 0.01, 0.04, 0.04, 0.04.
  b.add(0.075, 0.0, 0.015, 0.01);
  EXPECT_NEAR(bed_height(b.x, b.r, footprint(0.09)), 0.04, 1e-15);
  // A second low column (the sixth, the median of an even count: 0.01, 0.01, 0.01, 0.04, 0.04,
  // 0.04 gives the mean of the two middle ones).
  b.add(0.075, 0.0, 0.045, 0.01);
  EXPECT_NEAR(bed_height(b.x, b.r, footprint(0.09)), 0.5 * (0.01 + 0.04), 1e-15);
  EXPECT_EQ(bed_height({}, {}, footprint()), 0.0);
}

TEST(BedHeight, MeasuredFromTheFloorAlongTheUpAxis) {
  // The same bed with z up and the floor at z = -1: heights are unchanged.
  const Bed b = two_layer_bed();
  std::vector<double> xz(b.x.size());
  for (std::size_t i = 0; i < b.r.size(); ++i) {
    xz[3 * i] = b.x[3 * i];
    xz[3 * i + 1] = b.x[3 * i + 2];
    xz[3 * i + 2] = b.x[3 * i + 1] - 1;
  }
  BedFootprint f = footprint();
  f.up_axis = 2;
  f.floor = -1;
  EXPECT_NEAR(bed_height(xz, b.r, f), 0.04, 1e-15);
  f.up_axis = 3;
  EXPECT_THROW(bed_height(xz, b.r, f), std::invalid_argument);
  EXPECT_THROW(bed_height(xz, b.r, footprint(0.0)), std::invalid_argument);
}

TEST(AnalyzeState, NormalisedHeightsOfTwoLayerBed) {
  const Bed b = two_layer_bed();
  AnalysisParams p;
  p.rv = 0.03;
  p.radius_min = 0.005;
  p.radius_max = 0.015;
  p.bed = footprint();
  const StateAnalysis s = analyze_state(b.x, b.v, b.r, p);
  EXPECT_NEAR(s.H_PB, 0.04, 1e-15);
  EXPECT_NEAR(s.Y_small, 0.005 / 0.04, 1e-14);
  EXPECT_NEAR(s.Y_large, 0.025 / 0.04, 1e-14);
  EXPECT_NEAR(s.Y_all, (4 * 0.005 + 3 * 0.025) / 7 / 0.04, 1e-14);
  EXPECT_EQ(s.Pi, 0.0);  // a bed at rest
  // Heights count from the floor: the same bed on a floor at y = -1 gives the same <Y>.
  Bed low = b;
  for (std::size_t i = 0; i < low.r.size(); ++i) low.x[3 * i + 1] -= 1;
  AnalysisParams lowered = p;
  lowered.bed.floor = -1;
  EXPECT_NEAR(analyze_state(low.x, low.v, low.r, lowered).Y_small, s.Y_small, 1e-12);
  // Radius range [0.005, 0.02]: large = [0.017, 0.02] holds no particle.
  p.radius_max = 0.02;
  EXPECT_TRUE(std::isnan(analyze_state(b.x, b.v, b.r, p).Y_large));
  EXPECT_EQ(to_row(s).size(), state_columns().size());
  EXPECT_EQ(to_row(s)[7], s.H_PB);
  EXPECT_EQ(state_columns()[7], "H_PB");
}

TEST(AnalysisParams, FromScene) {
  const granmix::Scene scene = granmix::default_scene();
  const AnalysisParams p = analysis_params(scene, {});
  EXPECT_EQ(p.rv, scene.analysis.rv);
  EXPECT_EQ(p.radius_min, scene.particles.radius_min);
  EXPECT_EQ(p.radius_max, scene.particles.radius_max);
  EXPECT_EQ(p.bed.up_axis, 1);
  EXPECT_EQ(p.bed.floor, scene.domain.min[1]);
  EXPECT_EQ(p.bed.lo[0], scene.domain.min[0]);
  EXPECT_EQ(p.bed.hi[1], scene.domain.max[2]);
  EXPECT_EQ(p.bed.column, 2 * scene.particles.radius_max);

  granmix::Scene csv = scene;  // a bed from a file: no generator range, taken from the radii
  csv.particles.radius_min = csv.particles.radius_max = 0;
  csv.gravity = {0, 0, -9.81};
  const AnalysisParams q = analysis_params(csv, {0.004, 0.002, 0.003});
  EXPECT_EQ(q.radius_min, 0.002);
  EXPECT_EQ(q.radius_max, 0.004);
  EXPECT_EQ(q.bed.up_axis, 2);
  EXPECT_EQ(q.bed.lo[1], scene.domain.min[1]);
  EXPECT_THROW(analysis_params(csv, {}), std::invalid_argument);
  csv.gravity = {0, 0, 9.81};
  EXPECT_THROW(analysis_params(csv, {0.004}), std::invalid_argument);
}

}  // namespace
