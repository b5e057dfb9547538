#pragma once
//! How a run's intervals become whole steps of dt.
#include <scene/scene.hpp>

#include <cstdint>
#include <ostream>

namespace granmix {

//! Intervals in whole steps of dt: steps_per_row = max(1, round(timeseries_interval / dt));
//! steps_per_snapshot = the multiple of steps_per_row nearest to snapshot_interval / dt (at
//! least one), so that every snapshot coincides with a row; total_steps = round(duration / dt)
//! (at least 1), 0 for settle_only; settle_steps = round(settle / dt), 0 when not settling;
//! steps_per_checkpoint: like steps_per_snapshot, the multiple of steps_per_row nearest to
//! checkpoint_interval / dt (at least one row). Throws InputError when a count of steps, rows
//! or snapshots would exceed 2^53 (an absurd duration or interval for the dt).
struct Schedule {
  double dt = 0;
  std::int64_t steps_per_row = 1, steps_per_snapshot = 1, total_steps = 0, settle_steps = 0;
  std::int64_t steps_per_checkpoint = 1;
};
Schedule make_schedule(const Scene& scene, double dt, bool settle, bool settle_only);

//! round(interval / dt), at least 1. Counts of steps stay below 2^53 (exact in a double, far
//! from int64 overflow): beyond it a duration or interval is absurd for the dt (2^53 steps of
//! 1 us are 285 years), and InputError names key.
std::int64_t whole_steps(double interval, double dt, const char* key = "time.duration");

//! A note on log (nullptr: none) when rounding to whole steps changed an interval noticeably.
void note_rounding(std::ostream* log, const char* key, double wanted, std::int64_t steps, double dt);

}  // namespace granmix
