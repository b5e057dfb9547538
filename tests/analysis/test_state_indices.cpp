// The mixing indices in analyze_state: each computed where its switch is on (as lacey_index,
// nearest_neighbour_index, doucet_* give it), NaN where off; the scene's keys in analysis_params.
#include "analysis/nearest_neighbour.hpp"
#include "analysis/state.hpp"

#include "mixing_configurations.hpp"

#include <scene/scene.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

using namespace granmix::analysis;

TEST(AnalyzeState, EachMixingIndexFollowsItsSwitch) {
  granmix::test::Bed b = granmix::test::lattice(8, 8, 8, 0.0125);
  granmix::test::layer_radii(b, 1, 0.05);
  for (double& r : b.r) r *= 0.1;  // radii 1-2.4 mm in a 0.1 m box
  const std::vector<double> v(b.x.size(), 0.0);
  const granmix::Scene scene = granmix::default_scene(
      {"domain.min=[0,0,0]", "domain.max=[0.1,0.1,0.1]", "particles.radius_min=0.001", "particles.radius_max=0.0024",
       "stirrer.start=[0,0]", "stirrer.size=[0.01,0.01]", "stirrer.stroke=0.01", "analysis.lacey_cell=5"});
  AnalysisParams p = analysis_params(scene, b.r);
  EXPECT_TRUE(p.lacey && p.nearest_neighbour && p.doucet);
  EXPECT_EQ(p.classes, ClassSplit::median);
  EXPECT_EQ(p.lacey_params.fraction, LaceyFraction::volume);
  EXPECT_EQ(p.lacey_params.cell, 5 * 2 * 0.0024);  // 4 cells of 0.025 m along each axis
  EXPECT_EQ(p.lacey_params.min_count, 5);
  EXPECT_EQ(p.neighbours, 12);
  EXPECT_EQ(p.lacey_params.hi, scene.domain.max);

  const PositionReference ref = make_position_reference(b.x, b.id);
  const StateAnalysis s = analyze_state(b.x, v, b.r, b.id, p, &ref);
  const auto classes = size_classes(b.r, ClassSplit::median, radius_classes(p.radius_min, p.radius_max, 0.2));
  EXPECT_EQ(s.Lacey, lacey_index(b.x, b.r, b.id, classes, p.lacey_params).M);
  EXPECT_EQ(s.NNM, nearest_neighbour_index(b.x, b.id, classes, 12));
  EXPECT_EQ(s.Doucet_radius, doucet_radius(b.x, b.r, b.id).lambda);
  EXPECT_EQ(s.Doucet_radius_dy, doucet_radius(b.x, b.r, b.id).direction[1]);
  EXPECT_NEAR(s.Doucet_position, 1.0, 1e-12);
  EXPECT_NEAR(s.Lacey, 0.0, 1e-12);  // layered along the cells' faces
  EXPECT_TRUE(std::isnan(analyze_state(b.x, v, b.r, b.id, p).Doucet_position)) << "no reference";

  p.lacey = p.nearest_neighbour = p.doucet = false;
  const StateAnalysis off = analyze_state(b.x, v, b.r, b.id, p, &ref);
  for (const double x :
       {off.Lacey, off.NNM, off.Doucet_radius, off.Doucet_radius_dx, off.Doucet_position, off.Doucet_position_dz})
    EXPECT_TRUE(std::isnan(x));
  EXPECT_EQ(off.Pi, s.Pi);
  EXPECT_EQ(off.H_PB, s.H_PB);

  const std::vector<double> row = to_row(s);
  ASSERT_EQ(row.size(), state_columns().size());
  EXPECT_EQ(state_columns()[8], "Lacey");
  EXPECT_EQ(row[8], s.Lacey);
  EXPECT_EQ(state_columns().back(), "Doucet_position_dz");
}

TEST(AnalysisParams, TheMixingIndicesFromTheScene) {
  const granmix::Scene scene =
      granmix::default_scene({"analysis.mixing_classes=y_classes", "analysis.lacey=false", "analysis.lacey_cell=3",
                              "analysis.lacey_fraction=count", "analysis.lacey_min_count=2",
                              "analysis.nearest_neighbour=false", "analysis.neighbours=6", "analysis.doucet=false"});
  const AnalysisParams p = analysis_params(scene, {});
  EXPECT_EQ(p.classes, ClassSplit::y_classes);
  EXPECT_FALSE(p.lacey || p.nearest_neighbour || p.doucet);
  EXPECT_EQ(p.lacey_params.cell, 3 * 2 * scene.particles.radius_max);
  EXPECT_EQ(p.lacey_params.fraction, LaceyFraction::count);
  EXPECT_EQ(p.lacey_params.min_count, 2);
  EXPECT_EQ(p.neighbours, 6);
}

}  // namespace
