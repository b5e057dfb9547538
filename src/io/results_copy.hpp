#pragma once
//! The results copy of a run's output: what tables and figures are made from, small enough to
//! keep in a repository (a study's results/). It holds
//!   the root attributes (scene, granmix_version, backend, threads, dt, layout_version),
//!   /summary whole (P_B and every result the run computed from all its rows),
//!   /timeseries every `row_stride`-th row (the first row, then every stride-th, and the last),
//!     each column gzip-compressed; group attributes row_stride and rows_in_run say so,
//!   /snapshots: only those nearest to the asked-for times (their groups copied whole).
//! It is a granmix output file: the readers, `granmix plot` and `granmix analyze` (on its
//! snapshots) open it.
#include <cstddef>
#include <string>
#include <vector>

namespace granmix {

struct ResultsCopyOptions {
  double row_interval = 0.05;          //!< [s] the stride is round(row_interval / the run's row interval), at least 1
  std::vector<double> snapshot_times;  //!< [s] keep the snapshot nearest to each
};

//! Writes the copy of src to dst (by a temporary name and a rename). Throws IoError.
void write_results_copy(const std::string& src, const std::string& dst, const ResultsCopyOptions& options);

}  // namespace granmix
