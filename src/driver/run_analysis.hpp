#pragma once
//! The analysis in and after a run: P_B of a finished run from its /timeseries columns, and
//! `granmix analyze FILE` (the per-snapshot analysis of analyze_file, stored and printed).
#include <analysis/analyze_file.hpp>
#include <analysis/stroke_ends.hpp>
#include <io/summary.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace granmix {

struct Scene;

//! At the end of a run: P_B from the /timeseries columns t, Pi_x, Pi_y, Pi_z of path (all rows
//! in the file, so a restarted run's rows before its checkpoint count too), by
//! analysis::time_averaged over the scene's analysis.window clipped to the rows (the window may
//! reach past the run: the paper's [0, 100] s for a 40 s run uses [0, 40] s). Written to the
//! /summary attributes P_B, P_B_x, P_B_y, P_B_z [m/s], t1, t2 [s] (the window integrated),
//! window [s] (requested, 2 values), samples (rows in the window), source = "timeseries".
//! With analysis.exclude_stroke_ends = h > 0 also P_B without the stroke ends over the same
//! window (write_stroke_end_summary). Returns nothing (and writes nothing) when fewer than 2
//! rows fall in the window or a Pi column holds NaN (no analysis); note says why. Throws IoError.
std::optional<analysis::TimeAverage> write_timeseries_summary(const std::string& path, const Scene& scene,
                                                              std::string* note = nullptr);

//! The /summary attributes of P_B without the stroke ends (analysis/stroke_ends.hpp), from the
//! /timeseries rows, beside the full P_B:
//!   P_B_without_stroke_ends, P_B_x_..., P_B_y_..., P_B_z_without_stroke_ends [m/s]
//!   P_B_with_stroke_ends [m/s]      the full P_B of the same rows over the same window
//!   exclude_stroke_ends [s]         the half-width h of the intervals left out
//!   window_without_stroke_ends [s]  the window integrated (t1, t2: clipped to the rows)
//!   kept_time_without_stroke_ends [s], samples_without_stroke_ends, stroke_ends (count)
constexpr const char* kWithoutStrokeEnds = "_without_stroke_ends";
void write_stroke_end_summary(const std::string& path, const analysis::StrokeEndAverage& average);
//! Those attributes, for a writer of several at once.
SummaryAttributes stroke_end_attributes(const analysis::StrokeEndAverage& average);

//! Both P_B of path's /timeseries rows over window (clipped to the rows), with and without the
//! stroke ends of scene's bar schedule, half-width h (checked by the caller). Nothing when the
//! rows cannot give it (NaN Pi columns, fewer than 2 rows, no overlap, nothing kept); note says
//! why. Throws IoError.
std::optional<analysis::StrokeEndAverage> stroke_end_average(const std::string& path, const Scene& scene,
                                                             std::array<double, 2> window, double half_width,
                                                             std::string* note = nullptr);

//! The run's own P_B, P_B_x, P_B_y, P_B_z, t1, t2 from /summary; nothing when absent or unreadable.
std::optional<analysis::TimeAverage> read_run_summary(const std::string& path);

//! One option of `granmix analyze` that sets a mixing-index key of the stored scene: the key
//! ("analysis.lacey_cell"; the option is its last part with '-' for '_': "--lacey-cell"), the
//! switch of the index it turns on (nullptr: a key of both Lacey and NNM), whether its value is
//! text (quoted in the scene override) or a number, and its help.
struct MixingIndexOption {
  const char* key;
  const char* index_switch;
  bool text;
  const char* type_name;
  const char* help;
};

struct AnalyzeOptions {
  std::string file;
  std::optional<std::array<double, 2>> window;  //!< --window T1 T2 [s]
  std::optional<double> rv;                     //!< --rv R [m]
  std::optional<double> exclude_stroke_ends;    //!< --exclude-stroke-ends H [s]
  //! The mixing-index options given, (its entry of mixing_index_options(), value as typed), in
  //! that list's order; each sets its key of the stored scene (its range is the key's) and turns
  //! its index on where the run had it off.
  std::vector<std::pair<const MixingIndexOption*, std::string>> mixing_index_values;
};

//! Every mixing-index option of `granmix analyze`: the one list the command line, the
//! overrides and the help are made from.
const std::vector<MixingIndexOption>& mixing_index_options();
//! "--lacey-cell" of "analysis.lacey_cell".
std::string option_name(const MixingIndexOption& option);

//! The scene overrides of the options' mixing-index keys, with the option each comes from:
//! (option, "analysis.key=value"), and (option, "analysis.index_switch=true").
std::vector<std::pair<std::string, std::string>> analysis_overrides(const AnalyzeOptions& options);

//! `granmix analyze`: analyze_file + write_analysis (the snapshot-based P_B goes to the
//! *_snapshots attributes of /summary, beside the run's own P_B from /timeseries, which stays),
//! P_B without the stroke ends when --exclude-stroke-ends H is given or the stored scene's
//! analysis.exclude_stroke_ends > 0 (from the /timeseries rows over the analysis window: the
//! --window or the scene's; write_stroke_end_summary), and a short table on out: the run's P_B,
//! the snapshots' P_B, the P_B without the stroke ends, in cm/s, then one line per snapshot
//! (t, Pi in cm/s, Y_small, Y_large, Y_all, H_PB, Lacey, NNM, Doucet_radius, Doucet_position).
//! Throws InputError before writing anything (key "analyze") when the file cannot be read or
//! analysed (missing, not HDF5, truncated, not a granmix file, bad stored scene, a window with
//! fewer than 2 snapshots, bad --window or --rv), (key: the option) for a mixing-index option
//! outside its key's range or not one of mixing_index_options() (the scene's rule,
//! apps/scenes/README.md [analysis]),
//! or (key "--exclude-stroke-ends" or "analysis.exclude_stroke_ends") for a half-width
//! outside [0, stirrer.period / 4), a scene without a moving stirrer, or (option given) rows
//! that cannot give it; IoError when the results cannot be written.
int analyze_job(const AnalyzeOptions& options, std::ostream& out);

}  // namespace granmix
