#pragma once
//! One /timeseries row of `granmix run` and its columns (their names and units: run_columns(),
//! then analysis::state_measures()): t, the bed's kinetic and rotational energies,
//! max_overlap_ratio, bar_x (the schedule's left face, NaN without a stirrer), bar_position (the
//! left face where the bar stands: the schedule's with the rigid drive), bar_force_x (the
//! x-force the particles exert on the bar at the row's step; 0 without a stirrer),
//! bar_stalled_steps (steps since the previous row in which the force-limited drive stood
//! still; 0 with the rigid drive), then the analysis of the state at that row (NaN when the
//! scene's gravity points up its axis, for which the analysis has no floor).
#include "driver/observables.hpp"
#include "driver/timeseries_columns.hpp"

#include <analysis/state.hpp>
#include <io/snapshot.hpp>
#include <scene/scene.hpp>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace granmix {

//! What the engine says about a row's state besides the particles.
struct EngineRowState {
  double t = 0;
  double max_overlap_ratio = 0;  //!< >= 0
  double bar_x = 0, bar_position = 0, bar_force_x = 0;
  std::int64_t stalled_steps = 0;  //!< the drive's count since t = 0 of the engine
};

//! A row's values besides the analysis of its state.
struct RunRowValues {
  EngineRowState engine;
  BedEnergies energies;
  std::int64_t stalled_since_previous_row = 0;
};

//! One of the run's own /timeseries columns: its name, its unit and its value in a row.
//! run_columns() is the one list of them, in column order (the analysis columns,
//! analysis::state_measures(), follow): the column names and the row builder walk it, so a new
//! column is a line there (and, for a new engine value, a member of EngineRowState).
struct RunColumn {
  const char* name;
  const char* unit;
  double (*value)(const RunRowValues&);
};
const std::vector<RunColumn>& run_columns();

template <class Sim>
EngineRowState engine_row_state(const Sim& sim) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const bool has_bar = sim.config().has_bar;
  EngineRowState e;
  e.t = sim.time();
  // The engine's max reduction starts from the lowest double, which it returns when nothing
  // touches; the time series records that as no overlap.
  e.max_overlap_ratio = std::max(0.0, sim.max_overlap_ratio());
  e.bar_x = has_bar ? sim.bar_state(e.t).lo.x : nan;
  e.bar_position = has_bar ? sim.bar().lo.x : nan;
  e.bar_force_x = sim.bar_force_x();
  e.stalled_steps = sim.bar_drive().stalled_steps;
  return e;
}

//! The row of a state: the engine's values, the bed's energies, the stalled steps since the
//! previous row's count, and the analysis of snap (NaN without analysis parameters), with
//! reference as Doucet_position's t = 0 positions (none: that column reads NaN).
std::vector<double> timeseries_row(const EngineRowState& engine, const BedEnergies& energies,
                                   std::int64_t stalled_at_previous_row, const Snapshot& snap,
                                   const std::optional<analysis::AnalysisParams>& analysis,
                                   const analysis::PositionReference* reference = nullptr);

//! kinetic_energy + rotational_energy of a row (0 for a row too short to hold them).
double row_energy(const std::vector<double>& row);

//! The parameters of the analysis columns for this scene and bed (the radius range and the
//! floor do not change during a run); none, with the reason on log, when the scene has no
//! analysis or its footprint is more than 1e7 H_PB columns.
std::optional<analysis::AnalysisParams> row_analysis_params(const Scene& scene, const HostParticles& host,
                                                            std::ostream* log);

}  // namespace granmix
