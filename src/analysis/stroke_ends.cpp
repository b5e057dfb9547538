// P_B without the intervals around the bar's stroke ends (see stroke_ends.hpp).
#include "analysis/stroke_ends.hpp"

#include "scene/scene.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace granmix::analysis {

BarMotion bar_schedule(const Scene& scene) {
  if (!scene.stirrer) throw std::invalid_argument("the scene has no [stirrer], so no stroke ends");
  BarMotion b;
  b.stroke = scene.stirrer->stroke;
  b.period = scene.stirrer->period;
  return b;
}

std::vector<double> stroke_end_times(const BarMotion& bar, double t1, double t2) {
  std::vector<double> ends;
  if (!(bar.stroke > 0) || !(bar.period > 0)) return ends;
  const double half = 0.5 * bar.period;
  for (double k = std::max(1.0, std::ceil(t1 / half)); k * half <= t2; k += 1) ends.push_back(k * half);
  return ends;
}

std::vector<std::array<double, 2>> kept_intervals(const BarMotion& bar, double h, double t1, double t2) {
  if (!(t1 < t2)) throw std::invalid_argument("kept_intervals: the window must satisfy t1 < t2");
  if (!(h >= 0 && h < 0.25 * bar.period))
    throw std::invalid_argument("kept_intervals: the half-width must be in [0, period / 4)");
  std::vector<std::array<double, 2>> kept;
  double from = t1;
  for (double e : stroke_end_times(bar, t1 - h, t2 + h)) {
    if (e - h > from) kept.push_back({from, std::min(e - h, t2)});
    from = std::max(from, e + h);
    if (from >= t2) break;
  }
  if (from < t2) kept.push_back({from, t2});
  kept.erase(std::remove_if(kept.begin(), kept.end(), [](const auto& p) { return !(p[1] > p[0]); }), kept.end());
  return kept;
}

StrokeEndAverage time_averaged_without_stroke_ends(const std::vector<double>& t, const std::vector<double>& Pi_x,
                                                   const std::vector<double>& Pi_y, const std::vector<double>& Pi_z,
                                                   double t1, double t2, const BarMotion& bar, double h) {
  StrokeEndAverage out;
  out.full = time_averaged(t, Pi_x, Pi_y, Pi_z, t1, t2);  // checks the series, clips the window
  out.half_width = h;
  const std::vector<std::array<double, 2>> pieces = kept_intervals(bar, h, out.full.t1, out.full.t2);
  out.stroke_ends = stroke_end_times(bar, out.full.t1 - h, out.full.t2 + h).size();
  for (const auto& p : pieces) out.kept_time += p[1] - p[0];
  if (!(out.kept_time > 0))
    throw std::invalid_argument("no time of the window [" + std::to_string(out.full.t1) + ", " +
                                std::to_string(out.full.t2) + "] s is left without the stroke ends");
  const std::vector<double>* pi[3] = {&Pi_x, &Pi_y, &Pi_z};
  double mean_square[3];
  for (int axis = 0; axis < 3; ++axis) {
    double integral = 0;
    for (const auto& p : pieces) integral += integrated_square(t, *pi[axis], p[0], p[1]);
    mean_square[axis] = integral / out.kept_time;
  }
  out.without.t1 = out.full.t1;
  out.without.t2 = out.full.t2;
  for (double s : t)
    for (const auto& p : pieces)
      if (s >= p[0] && s <= p[1]) {
        ++out.without.samples;
        break;
      }
  out.without.P_B_x = std::sqrt(mean_square[0]);
  out.without.P_B_y = std::sqrt(mean_square[1]);
  out.without.P_B_z = std::sqrt(mean_square[2]);
  out.without.P_B = std::sqrt(mean_square[0] + mean_square[1] + mean_square[2]);
  return out;
}

}  // namespace granmix::analysis
