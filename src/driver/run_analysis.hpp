#pragma once
//! The analysis in and after a run: P_B of a finished run from its /timeseries columns, and
//! `granmix analyze FILE` (the per-snapshot analysis of analyze_file, stored and printed).
#include <analysis/analyze_file.hpp>

#include <array>
#include <optional>
#include <ostream>
#include <string>

namespace granmix {

struct Scene;

//! At the end of a run: P_B from the /timeseries columns t, Pi_x, Pi_y, Pi_z of path (all rows
//! in the file, so a restarted run's rows before its checkpoint count too), by
//! analysis::time_averaged over the scene's analysis.window clipped to the rows (the window may
//! reach past the run: the paper's [0, 100] s for a 40 s run uses [0, 40] s). Written to the
//! /summary attributes P_B, P_B_x, P_B_y, P_B_z [m/s], t1, t2 [s] (the window integrated),
//! window [s] (requested, 2 values), samples (rows in the window), source = "timeseries".
//! Returns nothing (and writes nothing) when fewer than 2 rows fall in the window or a Pi
//! column holds NaN (no analysis); note says why. Throws IoError.
std::optional<analysis::TimeAverage> write_timeseries_summary(const std::string& path, const Scene& scene,
                                                              std::string* note = nullptr);

struct AnalyzeOptions {
  std::string file;
  std::optional<std::array<double, 2>> window;  //!< --window T1 T2 [s]
  std::optional<double> rv;                     //!< --rv R [m]
};

//! `granmix analyze`: analyze_file + write_analysis (the snapshot-based /summary then replaces
//! the run's; source = "snapshots"), and a short table on out: P_B and its components in cm/s,
//! then one line per snapshot (t, Pi in cm/s, Y_small, Y_large, Y_all, H_PB). Throws
//! InputError (key "analyze") when the file cannot be read or analysed (missing, not HDF5,
//! truncated, not a granmix file, bad stored scene, a window with fewer than 2 snapshots,
//! bad --window or --rv), IoError when the results cannot be written.
int analyze_job(const AnalyzeOptions& options, std::ostream& out);

}  // namespace granmix
