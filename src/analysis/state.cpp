// Per-state measures and their parameters from a scene (see state.hpp).
#include "analysis/state.hpp"

#include "analysis/mixing.hpp"
#include "scene/scene.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace granmix::analysis {

AnalysisParams analysis_params(const Scene& scene, const std::vector<double>& radii) {
  AnalysisParams p;
  p.rv = scene.analysis.rv;
  p.radius_min = scene.particles.radius_min;
  p.radius_max = scene.particles.radius_max;
  if (!(p.radius_max > 0)) {
    if (radii.empty()) throw std::invalid_argument("analysis_params: no radius range in the scene and no radii given");
    const auto [lo, hi] = std::minmax_element(radii.begin(), radii.end());
    p.radius_min = *lo;
    p.radius_max = *hi;
  }

  const auto& g = scene.gravity;
  int up = 1;
  if (g[0] != 0 || g[1] != 0 || g[2] != 0) {
    up = static_cast<int>(
        std::max_element(g.begin(), g.end(), [](double a, double b) { return std::abs(a) < std::abs(b); }) - g.begin());
    if (g[up] > 0) throw std::invalid_argument("analysis_params: gravity must point down its dominant axis");
  }
  p.bed.up_axis = up;
  p.bed.floor = scene.domain.min[up];
  int k = 0;
  for (int axis = 0; axis < 3; ++axis) {
    if (axis == up) continue;
    p.bed.lo[k] = scene.domain.min[axis];
    p.bed.hi[k] = scene.domain.max[axis];
    ++k;
  }
  p.bed.column = 2 * p.radius_max;
  return p;
}

StateAnalysis analyze_state(const std::vector<double>& x, const std::vector<double>& v, const std::vector<double>& r,
                            const AnalysisParams& params) {
  if (x.size() != 3 * r.size()) throw std::invalid_argument("analyze_state: x must hold 3 values per radius");
  StateAnalysis row;
  const MixingParameters pi = mixing_parameters(x, v, params.rv);
  row.Pi = pi.Pi;
  row.Pi_x = pi.Pi_x;
  row.Pi_y = pi.Pi_y;
  row.Pi_z = pi.Pi_z;

  row.H_PB = bed_height(x, r, params.bed);
  std::vector<double> height(r.size());
  for (std::size_t i = 0; i < r.size(); ++i) height[i] = x[3 * i + params.bed.up_axis] - params.bed.floor;
  const RadiusClasses c = radius_classes(params.radius_min, params.radius_max, params.class_fraction);
  // An all-inclusive interval: every particle, whatever the scene's nominal range says.
  const double inf = HUGE_VAL;
  row.Y_small = mean_height(height, r, c.small[0], c.small[1]) / row.H_PB;
  row.Y_large = mean_height(height, r, c.large[0], c.large[1]) / row.H_PB;
  row.Y_all = mean_height(height, r, -inf, inf) / row.H_PB;
  return row;
}

const std::vector<StateMeasure>& state_measures() {
  static const std::vector<StateMeasure> measures = {
      {"Pi", "m/s", &StateAnalysis::Pi},         {"Pi_x", "m/s", &StateAnalysis::Pi_x},
      {"Pi_y", "m/s", &StateAnalysis::Pi_y},     {"Pi_z", "m/s", &StateAnalysis::Pi_z},
      {"Y_small", "1", &StateAnalysis::Y_small}, {"Y_large", "1", &StateAnalysis::Y_large},
      {"Y_all", "1", &StateAnalysis::Y_all},     {"H_PB", "m", &StateAnalysis::H_PB}};
  return measures;
}

const std::vector<std::string>& state_columns() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const StateMeasure& m : state_measures()) n.emplace_back(m.name);
    return n;
  }();
  return names;
}

std::vector<double> to_row(const StateAnalysis& s) {
  std::vector<double> row;
  row.reserve(state_measures().size());
  for (const StateMeasure& m : state_measures()) row.push_back(s.*m.member);
  return row;
}

}  // namespace granmix::analysis
