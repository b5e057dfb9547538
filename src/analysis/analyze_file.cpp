// Offline analysis of an output file and its /analysis + /summary groups (see analyze_file.hpp).
#include "analysis/analyze_file.hpp"

#include "scene/scene.hpp"

#include <io/analysis_series.hpp>
#include <io/io_error.hpp>
#include <io/reader.hpp>

namespace granmix::analysis {

void AnalysisSeries::push(double time, const StateAnalysis& row) {
  t.push_back(time);
  Pi.push_back(row.Pi);
  Pi_x.push_back(row.Pi_x);
  Pi_y.push_back(row.Pi_y);
  Pi_z.push_back(row.Pi_z);
  Y_small.push_back(row.Y_small);
  Y_large.push_back(row.Y_large);
  Y_all.push_back(row.Y_all);
  H_PB.push_back(row.H_PB);
}

AnalysisResult analyze_file(const std::string& path, std::optional<std::array<double, 2>> window,
                            std::optional<double> rv) {
  const Scene scene = parse_scene(read_root_string_attribute(path, "scene"), {}, path + ":/scene");
  const std::vector<std::size_t> indices = snapshot_indices(path);
  if (indices.empty()) throw IoError(path, "no snapshot to analyse in '" + path + "'");

  AnalysisResult result;
  result.window = window.value_or(scene.analysis.window);
  for (std::size_t k = 0; k < indices.size(); ++k) {
    const Snapshot s = read_snapshot(path, indices[k]);
    if (k == 0) {
      result.params = analysis_params(scene, s.r);
      if (rv) result.params.rv = *rv;
    }
    result.series.push(s.t, analyze_state(s.x, s.v, s.r, result.params));
  }
  const AnalysisSeries& a = result.series;
  result.summary = time_averaged(a.t, a.Pi_x, a.Pi_y, a.Pi_z, result.window[0], result.window[1]);
  return result;
}

void write_analysis(const std::string& path, const AnalysisResult& result) {
  const AnalysisSeries& s = result.series;
  const std::vector<SeriesColumn> columns = {
      {"t", "s", &s.t},           {"Pi", "m/s", &s.Pi},         {"Pi_x", "m/s", &s.Pi_x},
      {"Pi_y", "m/s", &s.Pi_y},   {"Pi_z", "m/s", &s.Pi_z},     {"Y_small", "1", &s.Y_small},
      {"Y_large", "1", &s.Y_large}, {"Y_all", "1", &s.Y_all}, {"H_PB", "m", &s.H_PB}};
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
