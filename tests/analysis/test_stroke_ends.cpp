// The stroke ends of the bar's schedule and P_B with the intervals around them left out.
#include "analysis/stroke_ends.hpp"

#include "scene/input_error.hpp"
#include "scene/scene.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace {

using namespace granmix::analysis;
using granmix::BarMotion;

BarMotion paper_bar() { return bar_schedule(granmix::default_scene()); }  // stroke 0.1 m, period 20 s

TEST(StrokeEnds, AreWhereTheScheduleTurns) {
  const BarMotion bar = paper_bar();
  ASSERT_EQ(bar.period, 20.0);
  const std::vector<double> ends = stroke_end_times(bar, 0, 100);
  EXPECT_EQ(ends, (std::vector<double>{10, 20, 30, 40, 50, 60, 70, 80, 90, 100}));
  // The bar's velocity changes sign at each of them and nowhere between two of them.
  for (double e : ends) {
    const double before = bar.at(e - 1e-3, true).velocity.x, after = bar.at(e + 1e-3, true).velocity.x;
    EXPECT_LT(before * after, 0) << e;
  }
  for (double t = 0.25; t < 100; t += 0.5) {
    const double k = std::floor(t / 10);
    EXPECT_EQ(bar.at(t, true).velocity.x > 0, static_cast<long long>(k) % 2 == 0) << t;
  }
  // t = 0, where the bar starts from rest, is not a stroke end; a bar that does not move has none.
  EXPECT_EQ(stroke_end_times(bar, 0, 9.99), std::vector<double>{});
  BarMotion still = bar;
  still.stroke = 0;
  EXPECT_TRUE(stroke_end_times(still, 0, 100).empty());
}

TEST(StrokeEnds, KeptIntervals) {
  const BarMotion bar = paper_bar();
  using Pieces = std::vector<std::array<double, 2>>;
  EXPECT_EQ(kept_intervals(bar, 1, 0, 40), (Pieces{{0, 9}, {11, 19}, {21, 29}, {31, 39}}));
  EXPECT_EQ(kept_intervals(bar, 1, 5, 10.5), (Pieces{{5, 9}}));
  EXPECT_EQ(kept_intervals(bar, 1, 10.5, 25), (Pieces{{11, 19}, {21, 25}}));  // the one at 10 reaches in
  EXPECT_TRUE(kept_intervals(bar, 1, 9.5, 10.5).empty());
  double total = 0;
  for (const auto& p : kept_intervals(bar, 0, 0, 40)) total += p[1] - p[0];
  EXPECT_EQ(total, 40.0);                                              // h = 0 leaves everything
  EXPECT_THROW(kept_intervals(bar, 5, 0, 40), std::invalid_argument);  // h >= period / 4
  EXPECT_THROW(kept_intervals(bar, -1, 0, 40), std::invalid_argument);
  EXPECT_THROW(kept_intervals(bar, 1, 3, 3), std::invalid_argument);
}

// Rows every 0.5 s over [0, 20]: Pi_x = 1, Pi_y = Pi_z = 0, except a spike Pi_x = 10 at the rows
// 9.5, 10, 10.5 around the stroke end at 10 s.
struct Series {
  std::vector<double> t, x, y, z;
  Series() {
    for (int i = 0; i <= 40; ++i) {
      const double s = 0.5 * i;
      t.push_back(s);
      x.push_back(s >= 9.5 && s <= 10.5 ? 10 : 1);
      y.push_back(0);
      z.push_back(0);
    }
  }
};

TEST(StrokeEnds, PBWithoutTheSpike) {
  const Series s;
  const StrokeEndAverage a = time_averaged_without_stroke_ends(s.t, s.x, s.y, s.z, 0, 20, paper_bar(), 1);
  // Kept: [0, 9] and [11, 19] (the end at 20 s takes [19, 20]), where Pi_x^2 = 1 throughout.
  EXPECT_EQ(a.kept_time, 17.0);
  EXPECT_EQ(a.stroke_ends, 2u);
  EXPECT_EQ(a.without.P_B_x, 1.0);
  EXPECT_EQ(a.without.P_B, 1.0);
  EXPECT_EQ(a.without.P_B_y, 0.0);
  EXPECT_EQ(a.without.samples, 19u + 17u);  // rows 0 .. 9 and 11 .. 19
  // The full P_B is time_averaged's: trapezoids of Pi_x^2 = 1 + (99 / 2 * 0.5 * 2 + 99 * 1) / 20.
  const TimeAverage full = time_averaged(s.t, s.x, s.y, s.z, 0, 20);
  EXPECT_EQ(a.full.P_B, full.P_B);
  EXPECT_NEAR(full.P_B_x * full.P_B_x, 1 + (2 * 0.25 * 99 + 99) / 20, 1e-12);
  // h = 0 leaves the whole window: both are the full P_B.
  const StrokeEndAverage none = time_averaged_without_stroke_ends(s.t, s.x, s.y, s.z, 0, 20, paper_bar(), 0);
  EXPECT_NEAR(none.without.P_B, full.P_B, 1e-15);
  EXPECT_EQ(none.kept_time, 20.0);
  // Nothing left: an error, not a NaN.
  EXPECT_THROW(time_averaged_without_stroke_ends(s.t, s.x, s.y, s.z, 9.5, 10.5, paper_bar(), 1), std::invalid_argument);
}

TEST(StrokeEnds, SceneKeyIsValidatedWithItsRange) {
  EXPECT_EQ(granmix::default_scene({"analysis.exclude_stroke_ends=0.5"}).analysis.exclude_stroke_ends, 0.5);
  for (const char* bad : {"analysis.exclude_stroke_ends=5.0", "analysis.exclude_stroke_ends=-0.1"}) {
    try {
      granmix::default_scene({bad});
      ADD_FAILURE() << bad << " accepted";
    } catch (const granmix::InputError& e) {
      EXPECT_EQ(e.key(), "analysis.exclude_stroke_ends") << e.what();
      EXPECT_NE(std::string(e.what()).find("[0, 5.0)"), std::string::npos) << e.what();
    }
  }
  // Without a stirrer there are no stroke ends: only 0.
  std::string text(granmix::paper_scene_text());
  text.erase(text.find("[stirrer]"), text.find("[particles]") - text.find("[stirrer]"));
  EXPECT_EQ(granmix::parse_scene(text).analysis.exclude_stroke_ends, 0.0);
  try {
    granmix::parse_scene(text, {"analysis.exclude_stroke_ends=1"});
    ADD_FAILURE() << "accepted without a stirrer";
  } catch (const granmix::InputError& e) {
    EXPECT_EQ(e.key(), "analysis.exclude_stroke_ends") << e.what();
    EXPECT_NE(std::string(e.what()).find("no moving stirrer"), std::string::npos) << e.what();
  }
}

}  // namespace
