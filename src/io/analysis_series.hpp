#pragma once
//! The /analysis group of an output file, written by `granmix analyze`: one 1-D float64
//! dataset per measure, one value per snapshot, each with a `units` attribute.
#include <io/summary.hpp>

#include <string>
#include <vector>

namespace granmix {

struct SeriesColumn {
  std::string name, units;
  const std::vector<double>* values = nullptr;
};

//! Replaces /analysis of path with the columns (so a shorter rerun leaves no stale rows) and
//! writes the summary attributes into /summary (write_summary), in one opening of the file.
//! Throws IoError.
void write_analysis_series(const std::string& path, const std::vector<SeriesColumn>& columns,
                           const SummaryAttributes& summary);

}  // namespace granmix
