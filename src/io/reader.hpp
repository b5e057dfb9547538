#pragma once
//! Reading granmix output files (e.g. `granmix run --initial bed.h5`, restart, analysis).
//! Every function opens the file read-only, and throws IoError naming the file for a missing
//! file, a file that is not HDF5 or is truncated, a missing group, dataset or attribute, and
//! wrong shapes or types.
#include <io/output_file.hpp>
#include <io/snapshot.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace granmix {

//! Number of /snapshots/NNNNNN groups.
std::size_t count_snapshots(const std::string& path);
//! The indices of the /snapshots/NNNNNN groups, increasing (a group deleted by hand leaves a
//! gap, which is why they are listed rather than counted); IoError "no /snapshots group" when
//! the file has none.
std::vector<std::size_t> snapshot_indices(const std::string& path);
//! Snapshot NNNNNN = index.
Snapshot read_snapshot(const std::string& path, std::size_t index);
//! The snapshot with the highest index; IoError if the file has none.
Snapshot read_last_snapshot(const std::string& path);

//! Names of the /timeseries columns, in the order they were declared.
std::vector<std::string> timeseries_columns(const std::string& path);
//! One /timeseries column (rows not yet flushed by a running writer are not in it).
std::vector<double> read_timeseries(const std::string& path, const std::string& name);

//! A string attribute of the root group (scene, granmix_version, backend).
std::string read_root_string_attribute(const std::string& path, const std::string& name);
//! All root attributes of the run.
RunAttributes read_run_attributes(const std::string& path);

}  // namespace granmix
