// Per-state measures and their parameters from a scene (see state.hpp).
#include "analysis/state.hpp"

#include "analysis/mixing.hpp"
#include "analysis/nearest_neighbour.hpp"
#include "scene/scene.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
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

  const AnalysisSpec& a = scene.analysis;
  p.lacey = a.lacey;
  p.nearest_neighbour = a.nearest_neighbour;
  p.doucet = a.doucet;
  p.classes = a.mixing_classes == MixingClasses::median ? ClassSplit::median : ClassSplit::y_classes;
  p.lacey_params.lo = scene.domain.min;
  p.lacey_params.hi = scene.domain.max;
  p.lacey_params.cell = a.lacey_cell * 2 * p.radius_max;
  p.lacey_params.fraction = a.lacey_fraction == LaceyBasis::volume ? LaceyFraction::volume : LaceyFraction::count;
  p.lacey_params.min_count = a.lacey_min_count;
  p.neighbours = static_cast<int>(a.neighbours);
  return p;
}

StateAnalysis analyze_state(const std::vector<double>& x, const std::vector<double>& v, const std::vector<double>& r,
                            const AnalysisParams& params) {
  std::vector<std::int64_t> index(r.size());
  std::iota(index.begin(), index.end(), std::int64_t{0});
  return analyze_state(x, v, r, index, params, nullptr);
}

StateAnalysis analyze_state(const std::vector<double>& x, const std::vector<double>& v, const std::vector<double>& r,
                            const std::vector<std::int64_t>& id, const AnalysisParams& params,
                            const PositionReference* reference) {
  if (x.size() != 3 * r.size()) throw std::invalid_argument("analyze_state: x must hold 3 values per radius");
  if (id.size() != r.size()) throw std::invalid_argument("analyze_state: id must hold one value per radius");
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

  if (params.lacey || params.nearest_neighbour) {
    const std::vector<SizeClass> classes = size_classes(r, params.classes, c);
    if (params.lacey) row.Lacey = lacey_index(x, r, id, classes, params.lacey_params).M;
    if (params.nearest_neighbour) row.NNM = nearest_neighbour_index(x, id, classes, params.neighbours);
  }
  if (params.doucet) {
    const DoucetIndex d = doucet_radius(x, r, id);
    row.Doucet_radius = d.lambda;
    row.Doucet_radius_dx = d.direction[0];
    row.Doucet_radius_dy = d.direction[1];
    row.Doucet_radius_dz = d.direction[2];
    if (reference) {
      const DoucetIndex p = doucet_position(x, id, *reference);
      row.Doucet_position = p.lambda;
      row.Doucet_position_dx = p.direction[0];
      row.Doucet_position_dy = p.direction[1];
      row.Doucet_position_dz = p.direction[2];
    }
  }
  return row;
}

const std::vector<StateMeasure>& state_measures() {
  static const std::vector<StateMeasure> measures = {{"Pi", "m/s", &StateAnalysis::Pi},
                                                     {"Pi_x", "m/s", &StateAnalysis::Pi_x},
                                                     {"Pi_y", "m/s", &StateAnalysis::Pi_y},
                                                     {"Pi_z", "m/s", &StateAnalysis::Pi_z},
                                                     {"Y_small", "1", &StateAnalysis::Y_small},
                                                     {"Y_large", "1", &StateAnalysis::Y_large},
                                                     {"Y_all", "1", &StateAnalysis::Y_all},
                                                     {"H_PB", "m", &StateAnalysis::H_PB},
                                                     {"Lacey", "1", &StateAnalysis::Lacey},
                                                     {"NNM", "1", &StateAnalysis::NNM},
                                                     {"Doucet_radius", "1", &StateAnalysis::Doucet_radius},
                                                     {"Doucet_radius_dx", "1", &StateAnalysis::Doucet_radius_dx},
                                                     {"Doucet_radius_dy", "1", &StateAnalysis::Doucet_radius_dy},
                                                     {"Doucet_radius_dz", "1", &StateAnalysis::Doucet_radius_dz},
                                                     {"Doucet_position", "1", &StateAnalysis::Doucet_position},
                                                     {"Doucet_position_dx", "1", &StateAnalysis::Doucet_position_dx},
                                                     {"Doucet_position_dy", "1", &StateAnalysis::Doucet_position_dy},
                                                     {"Doucet_position_dz", "1", &StateAnalysis::Doucet_position_dz}};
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
