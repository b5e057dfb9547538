#pragma once
//! Offline analysis of a granmix output file: the per-snapshot measures of analyze_state, and
//! P_B over a time window, stored back into the file as
//!   /analysis/<name>   1-D float64, one value per snapshot, name t or one of state_columns()
//!                      (Pi ... H_PB, the mixing indices Lacey ... Doucet_position_dz), attribute units
//!   /summary           attributes P_B_snapshots, P_B_x_snapshots, P_B_y_snapshots,
//!                      P_B_z_snapshots [m/s], t1_snapshots, t2_snapshots [s] (the window
//!                      integrated), window_snapshots [s] (the one requested, 2 values),
//!                      samples_snapshots, rv_snapshots [m]: beside the run's own P_B, P_B_x, ...
//!                      (from its /timeseries rows, run_analysis.hpp), which stay as they are
//! The groups' format is src/io's (analysis_series.hpp, summary.hpp). Do not call
//! write_analysis while a run is still writing the file (HDF5 allows one writer).
#include "analysis/mixing.hpp"
#include "analysis/state.hpp"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace granmix::analysis {

//! Columns of per-snapshot values, in snapshot order.
struct AnalysisSeries {
  std::vector<double> t;
  std::vector<StateAnalysis> rows;  //!< rows[k]: the measures of the snapshot at t[k]

  void push(double time, const StateAnalysis& row);
  std::size_t size() const { return t.size(); }
  //! One measure over the series, e.g. column(&StateAnalysis::Pi_x).
  std::vector<double> column(double StateAnalysis::*member) const;
};

struct AnalysisResult {
  AnalysisParams params;               //!< what the measures used (rv, radius range, columns, indices)
  bool position_reference = false;     //!< Doucet_position had its reference: a snapshot at t = 0
  std::array<double, 2> window{0, 0};  //!< the requested P_B window [s]
  AnalysisSeries series;
  TimeAverage summary;
};

//! Reads every snapshot of path (in index order) and computes the series and P_B. The scene
//! stored in the file gives the defaults (analysis.rv, analysis.window, the mixing indices'
//! keys, the radius range and the domain, see analysis_params); window and rv override them,
//! and so do scene_overrides ("analysis.lacey_cell=3", applied to the stored scene as parse_scene
//! applies overrides). Doucet_position's reference is the first snapshot when it is at t = 0
//! (the settled bed; NaN otherwise). Throws IoError for file problems, InputError for a bad
//! stored scene or override, std::invalid_argument when the window holds fewer than 2
//! snapshots (see time_averaged).
AnalysisResult analyze_file(const std::string& path, std::optional<std::array<double, 2>> window = std::nullopt,
                            std::optional<double> rv = std::nullopt,
                            const std::vector<std::string>& scene_overrides = {});

//! The suffix of the /summary attributes recomputed from the snapshots.
constexpr const char* kSnapshotSuffix = "_snapshots";

//! Writes /analysis and /summary into path (replacing an earlier /analysis, overwriting the
//! /summary attributes named above, leaving everything else alone). Throws IoError.
void write_analysis(const std::string& path, const AnalysisResult& result);

}  // namespace granmix::analysis
