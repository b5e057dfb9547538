#pragma once
//! The names of a run's /timeseries columns (timeseries_row.hpp has the columns themselves),
//! free of Kokkos for the host-only study code.

#include <string>
#include <vector>

namespace granmix {

//! The /timeseries columns, in order: run_columns(), then analysis::state_columns().
const std::vector<std::string>& timeseries_column_names();

}  // namespace granmix
