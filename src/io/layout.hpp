#pragma once
//! Names of the granmix output layout, shared by the writer, the reader and the XDMF sidecar.
//!   /                       attributes scene, granmix_version, backend, threads, dt, layout_version
//!   /timeseries/<column>    1-D float64, chunked, unlimited, all of equal length
//!   /snapshots/NNNNNN/      x, v, w (N x 3 float64), r (N float64), id (N int64), attribute t
//!   /summary                attributes only (summary.hpp)
//!   /analysis/<name>        1-D float64 per snapshot, attribute units (analysis_series.hpp)
#include <cstdio>
#include <string>

namespace granmix::layout {

constexpr const char* kTimeseries = "timeseries";
constexpr const char* kSnapshots = "snapshots";
constexpr const char* kSummary = "summary";
constexpr const char* kAnalysis = "analysis";
constexpr const char* kVersionAttribute = "granmix_version";  //!< its presence marks a granmix file
constexpr const char* kLayoutVersionAttribute = "layout_version";
constexpr long long kLayoutVersion = 1;

inline std::string snapshot_name(std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "%06zu", index);
  return name;
}

//! Index of a snapshot group name ("000042" -> 42), or -1 if it is not one.
inline long long parse_snapshot_name(const std::string& name) {
  if (name.size() < 6 || name.size() > 18) return -1;
  long long index = 0;
  for (char c : name) {
    if (c < '0' || c > '9') return -1;
    index = index * 10 + (c - '0');
  }
  return index;
}

inline std::string snapshot_path(std::size_t index) {
  return std::string("/") + kSnapshots + "/" + snapshot_name(index);
}

}  // namespace granmix::layout
