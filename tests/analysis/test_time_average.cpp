// P_B: the trapezoidal window integral of Pi_n^2 against hand-computed series.
#include "analysis/mixing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace {

using granmix::analysis::time_averaged;
using granmix::analysis::TimeAverage;

TEST(TimeAveraged, LinearPiOnZeroToTwo) {
  // Pi_x = t, Pi_y = 2t, Pi_z = 0 sampled every h on [0, 2]. The exact P_B_x is
  // sqrt((1/2) int_0^2 t^2 dt) = sqrt(4/3); for a quadratic the trapezoidal error is exactly
  // (b - a) h^2 f'' / 12 = h^2 / 3, so the rule gives sqrt((8/3 + h^2/3) / 2).
  const int steps = 200;
  const double h = 2.0 / steps;
  std::vector<double> t, px, py, pz;
  for (int k = 0; k <= steps; ++k) {
    t.push_back(k * h);
    px.push_back(k * h);
    py.push_back(2 * k * h);
    pz.push_back(0);
  }
  const TimeAverage p = time_averaged(t, px, py, pz, 0, 2);
  const double want_x = std::sqrt((8.0 / 3 + h * h / 3) / 2);
  EXPECT_NEAR(p.P_B_x, want_x, 1e-13);
  EXPECT_NEAR(p.P_B_x, std::sqrt(4.0 / 3), 1e-4);
  EXPECT_NEAR(p.P_B_y, 2 * want_x, 1e-13);
  EXPECT_EQ(p.P_B_z, 0.0);
  EXPECT_NEAR(p.P_B, std::sqrt(5.0) * want_x, 1e-13);
  EXPECT_EQ(p.t1, 0.0);
  EXPECT_EQ(p.t2, 2.0);
  EXPECT_EQ(p.samples, static_cast<std::size_t>(steps + 1));
}

TEST(TimeAveraged, InterpolatesAtWindowEdges) {
  // Pi_x = t at t = 0, 1, 2, 3: Pi_x^2 = 0, 1, 4, 9, linear in between. Over [0.5, 2.5]:
  //   [0.5, 1]: (0.5 + 1)/2 * 0.5 = 0.375;  [1, 2]: (1 + 4)/2 = 2.5;
  //   [2, 2.5]: Pi^2(2.5) = 6.5, (4 + 6.5)/2 * 0.5 = 2.625;  sum 5.5, mean 5.5 / 2 = 2.75.
  const std::vector<double> t = {0, 1, 2, 3}, px = {0, 1, 2, 3}, zero(4, 0.0);
  const TimeAverage p = time_averaged(t, px, zero, zero, 0.5, 2.5);
  EXPECT_NEAR(p.P_B_x, std::sqrt(2.75), 1e-15);
  EXPECT_EQ(p.P_B, p.P_B_x);
  EXPECT_EQ(p.samples, 2u);
  // y and z see the same integral of their own series.
  const TimeAverage q = time_averaged(t, zero, zero, px, 0.5, 2.5);
  EXPECT_EQ(q.P_B_z, p.P_B_x);
  EXPECT_EQ(q.P_B_x, 0.0);
}

TEST(TimeAveraged, ClipsWindowToSamplesAndHandlesUnevenSteps) {
  // Window past both ends: integrated over [0, 3] only. Uneven steps 0, 0.5, 3:
  // Pi^2 = 0, 0.25, 9: 0.5 * 0.125 + 2.5 * (0.25 + 9)/2 = 11.625, mean 11.625 / 3 = 3.875.
  const std::vector<double> t = {0, 0.5, 3}, px = {0, 0.5, 3}, zero(3, 0.0);
  const TimeAverage p = time_averaged(t, px, zero, zero, -1, 5);
  EXPECT_EQ(p.t1, 0.0);
  EXPECT_EQ(p.t2, 3.0);
  EXPECT_NEAR(p.P_B_x, std::sqrt(3.875), 1e-15);
  EXPECT_EQ(p.samples, 3u);
}

TEST(TimeAveraged, ConstantPiAveragesToItself) {
  const std::vector<double> t = {0, 0.3, 1.1, 2}, px(4, 0.25), py(4, 0.5), pz(4, 1.0);
  const TimeAverage p = time_averaged(t, px, py, pz, 0.1, 1.9);
  EXPECT_NEAR(p.P_B_x, 0.25, 1e-15);
  EXPECT_NEAR(p.P_B_y, 0.5, 1e-15);
  EXPECT_NEAR(p.P_B_z, 1.0, 1e-15);
  EXPECT_NEAR(p.P_B, std::sqrt(0.0625 + 0.25 + 1), 1e-15);
}

TEST(TimeAveraged, RejectsBadWindowsAndSeries) {
  const std::vector<double> t = {0, 1, 2, 3}, p = {1, 1, 1, 1};
  EXPECT_THROW(time_averaged(t, p, p, p, 0.5, 1.5), std::invalid_argument);  // one sample inside
  EXPECT_THROW(time_averaged(t, p, p, p, 4, 5), std::invalid_argument);      // none
  EXPECT_THROW(time_averaged(t, p, p, p, 2, 2), std::invalid_argument);      // t1 == t2
  EXPECT_THROW(time_averaged(t, p, p, {1, 1}, 0, 3), std::invalid_argument);
  EXPECT_THROW(time_averaged({0, 1, 1, 2}, p, p, p, 0, 3), std::invalid_argument);
  EXPECT_THROW(time_averaged({}, {}, {}, {}, 0, 3), std::invalid_argument);
  try {
    time_averaged(t, p, p, p, 0.5, 1.5);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("1 sample"), std::string::npos) << e.what();
  }
}

}  // namespace
