// Offline analysis of an output file and its /analysis + /summary groups (see analyze_file.hpp).
#include "analysis/analyze_file.hpp"

#include "scene/scene.hpp"

#include <io/analysis_series.hpp>
#include <io/io_error.hpp>
#include <io/reader.hpp>

namespace granmix::analysis {

void AnalysisSeries::push(double time, const StateAnalysis& row) {
  t.push_back(time);
  rows.push_back(row);
}

std::vector<double> AnalysisSeries::column(double StateAnalysis::*member) const {
  std::vector<double> values;
  values.reserve(rows.size());
  for (const StateAnalysis& row : rows) values.push_back(row.*member);
  return values;
}

AnalysisResult analyze_file(const std::string& path, std::optional<std::array<double, 2>> window,
                            std::optional<double> rv, const std::vector<std::string>& scene_overrides) {
  const Scene scene = parse_scene(read_root_string_attribute(path, "scene"), scene_overrides, path + ":/scene");
  const std::vector<std::size_t> indices = snapshot_indices(path);
  if (indices.empty()) throw IoError(path, "no snapshot to analyse in '" + path + "'");

  AnalysisResult result;
  result.window = window.value_or(scene.analysis.window);
  std::optional<PositionReference> reference;
  for (std::size_t k = 0; k < indices.size(); ++k) {
    const Snapshot s = read_snapshot(path, indices[k]);
    if (k == 0) {
      result.params = analysis_params(scene, s.r);
      if (rv) result.params.rv = *rv;
      if (s.t == 0 && result.params.doucet) reference = make_position_reference(s.x, s.id);
      result.position_reference = reference.has_value();
    }
    result.series.push(s.t, analyze_state(s.x, s.v, s.r, s.id, result.params, reference ? &*reference : nullptr));
  }
  const AnalysisSeries& a = result.series;
  result.summary = time_averaged(a.t, a.column(&StateAnalysis::Pi_x), a.column(&StateAnalysis::Pi_y),
                                 a.column(&StateAnalysis::Pi_z), result.window[0], result.window[1]);
  return result;
}

void write_analysis(const std::string& path, const AnalysisResult& result) {
  const AnalysisSeries& s = result.series;
  std::vector<std::vector<double>> values;
  values.reserve(state_measures().size());
  for (const StateMeasure& m : state_measures()) values.push_back(s.column(m.member));
  std::vector<SeriesColumn> columns = {{"t", "s", &s.t}};
  for (std::size_t k = 0; k < values.size(); ++k)
    columns.push_back({state_measures()[k].name, state_measures()[k].unit, &values[k]});
  // Beside the run's own P_B (P_B, t1, ... from /timeseries), never over it.
  const TimeAverage& p = result.summary;
  const std::string x = kSnapshotSuffix;
  const SummaryAttributes summary = {{"P_B" + x, p.P_B},
                                     {"P_B_x" + x, p.P_B_x},
                                     {"P_B_y" + x, p.P_B_y},
                                     {"P_B_z" + x, p.P_B_z},
                                     {"t1" + x, p.t1},
                                     {"t2" + x, p.t2},
                                     {"rv" + x, result.params.rv},
                                     {"window" + x, std::vector<double>(result.window.begin(), result.window.end())},
                                     {"samples" + x, static_cast<long long>(p.samples)}};
  write_analysis_series(path, columns, summary);
}

}  // namespace granmix::analysis
