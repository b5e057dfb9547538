// The run's results in /summary beyond P_B (see run_results.hpp).
#include "driver/run_results.hpp"

#include <analysis/stroke_ends.hpp>
#include <analysis/strokes.hpp>
#include <io/reader.hpp>
#include <scene/scene.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace granmix {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

const std::vector<RunResultField>& run_result_fields() {
  static const std::vector<RunResultField> fields{
      {"P_B", "m/s", "P_B over the analysis window (the paper's: the root of the time mean of Pi^2)"},
      {"P_B_x", "m/s", "P_B of Pi_x"},
      {"P_B_y", "m/s", "P_B of Pi_y"},
      {"P_B_z", "m/s", "P_B of Pi_z"},
      {"P_B_without_stroke_ends", "m/s", "P_B with +-analysis.exclude_stroke_ends around each stroke end left out"},
      {"Pi_mean", "m/s", "the plain time mean of Pi(t) over analysis.pi_mean_window"},
      {"P_B_strokes", "m/s", "the root of the mean over the complete strokes of P_B per stroke squared"},
      {"P_B_stroke_sem", "m/s", "the standard error of P_B from the strokes as blocks"},
      {"strokes", "1", "complete strokes of the bar in P_B's window"},
      {"Y_small_final", "1", "<Y> of the small particles at the last row"},
      {"Y_large_final", "1", "<Y> of the large particles at the last row"},
      {"Y_all_final", "1", "<Y> of all particles at the last row"},
      {"Y_small_mean", "1", "time mean of <Y> of the small particles over P_B's window"},
      {"Y_large_mean", "1", "time mean of <Y> of the large particles over P_B's window"},
      {"Y_all_mean", "1", "time mean of <Y> of all particles over P_B's window"},
      {"bar_stalled_fraction", "1", "fraction of the strokes' steps in which the bar stood still"},
      {"bar_travel_min", "m", "the shortest travel of the bar in one stroke"},
      {"Lacey_final", "1", "Lacey's mixing index at the last row (0 segregated, 1 random)"},
      {"Lacey_mean", "1", "time mean of Lacey's mixing index over P_B's window"},
      {"NNM_final", "1", "the nearest-neighbour mixing index at the last row (0 segregated, 1 random)"},
      {"NNM_mean", "1", "time mean of the nearest-neighbour mixing index over P_B's window"},
      {"Doucet_radius_final", "1", "Doucet's radius-position correlation at the last row (0 mixed)"},
      {"Doucet_radius_mean", "1", "time mean of Doucet's radius-position correlation over P_B's window"},
      {"Doucet_position_final", "1", "Doucet's correlation with the t = 0 positions at the last row (0 mixed)"},
      {"Doucet_position_mean", "1", "time mean of Doucet's correlation with the t = 0 positions over P_B's window"},
  };
  return fields;
}

SummaryAttributes run_results(const std::string& path, const Scene& scene, const analysis::TimeAverage& p) {
  const std::vector<std::string> columns = timeseries_columns(path);
  // A column the file does not have (one written by hand, or by an older granmix) gives NaN results.
  auto column = [&](const char* name) {
    return std::find(columns.begin(), columns.end(), name) == columns.end() ? std::vector<double>{}
                                                                            : read_timeseries(path, name);
  };
  const std::vector<double> t = read_timeseries(path, "t");
  SummaryAttributes out;
  const std::vector<double> pi = column("Pi");
  const auto& w = scene.analysis.pi_mean_window;
  out.push_back({"Pi_mean", pi.size() == t.size() ? analysis::time_mean(t, pi, w[0], w[1]) : kNaN});
  out.push_back({"pi_mean_window", std::vector<double>{std::max(w[0], t.front()), std::min(w[1], t.back())}});
  // The last row's value and the time mean over P_B's window of a column.
  const auto final_and_mean = [&](const char* name) {
    const std::vector<double> y = column(name);
    out.push_back({std::string(name) + "_final", y.empty() ? kNaN : y.back()});
    out.push_back({std::string(name) + "_mean", y.size() == t.size() ? analysis::time_mean(t, y, p.t1, p.t2) : kNaN});
  };
  for (const char* name : {"Y_small", "Y_large", "Y_all"}) final_and_mean(name);
  for (const char* name : {"Lacey", "NNM", "Doucet_radius", "Doucet_position"}) final_and_mean(name);
  analysis::StrokeBlocks blocks;
  blocks.p_b = blocks.p_b_sem = kNaN;
  if (scene.stirrer && scene.stirrer->stroke > 0 && scene.stirrer->period > 0) {
    const std::vector<double> px = read_timeseries(path, "Pi_x"), py = read_timeseries(path, "Pi_y"),
                              pz = read_timeseries(path, "Pi_z");
    const std::vector<double> bar = column("bar_position"), stalled = column("bar_stalled_steps");
    const analysis::StrokeSeries series{t, px, py, pz, pi, bar, stalled};
    blocks = analysis::stroke_blocks(series, p.t1, p.t2, analysis::bar_schedule(scene), read_run_attributes(path).dt);
  }
  std::vector<double> index, t1, t2, p_b, pi_mean, stalled, travel;
  double stalled_sum = 0, travel_min = kNaN;
  for (const analysis::Stroke& s : blocks.strokes) {
    index.push_back(static_cast<double>(s.index));
    t1.push_back(s.t1);
    t2.push_back(s.t2);
    p_b.push_back(s.p_b.P_B);
    pi_mean.push_back(s.pi_mean);
    stalled.push_back(s.stalled);
    travel.push_back(s.travel);
    stalled_sum += s.stalled;
    travel_min = std::isnan(travel_min) ? s.travel : std::min(travel_min, s.travel);
  }
  const auto n = static_cast<long long>(blocks.strokes.size());
  out.push_back({"P_B_strokes", blocks.p_b});
  out.push_back({"P_B_stroke_sem", blocks.p_b_sem});
  out.push_back({"strokes", n});
  out.push_back({"bar_stalled_fraction", n > 0 ? stalled_sum / static_cast<double>(n) : kNaN});
  out.push_back({"bar_travel_min", travel_min});
  if (n == 0) return out;  // no per-stroke arrays (an attribute of no values is not portable HDF5)
  out.push_back({"stroke_index", index});
  out.push_back({"stroke_t1", t1});
  out.push_back({"stroke_t2", t2});
  out.push_back({"P_B_per_stroke", p_b});
  out.push_back({"Pi_mean_per_stroke", pi_mean});
  out.push_back({"bar_stalled_per_stroke", stalled});
  out.push_back({"bar_travel_per_stroke", travel});
  return out;
}

}  // namespace granmix
