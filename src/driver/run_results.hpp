#pragma once
//! The run's results in /summary beyond P_B: one list (run_result_fields) of the scalar
//! attributes that a finished run writes from its /timeseries rows and that `granmix study`
//! tabulates per member and per setting, and the per-stroke arrays beside them.
//!
//! Scalars (NaN where the run cannot give one, e.g. no stirrer):
//!   Pi_mean [m/s]                   the plain time mean of Pi(t) over analysis.pi_mean_window
//!   Y_small_final, Y_large_final, Y_all_final   <Y> at the last row
//!   Y_small_mean, Y_large_mean, Y_all_mean      time means over P_B's window [t1, t2]
//!   P_B_strokes [m/s]               sqrt of the mean over the complete strokes of P_B,k^2
//!   P_B_stroke_sem [m/s]            its standard error from the strokes (analysis/strokes.hpp)
//!   strokes                         the number of complete strokes in [t1, t2]
//!   bar_stalled_fraction            the fraction of the strokes' steps the bar stood still
//!   bar_travel_min [m]              the shortest travel of a stroke (the stroke with the rigid drive)
//!   Lacey_final, NNM_final, Doucet_radius_final, Doucet_position_final    the mixing indices
//!                                   (analysis/state.hpp) at the last row
//!   Lacey_mean, NNM_mean, Doucet_radius_mean, Doucet_position_mean        their time means over
//!                                   P_B's window (NaN where a row in it holds NaN: an index turned
//!                                   off, or rows of an older granmix before a restart)
//! Arrays, one value per complete stroke k in [t1, t2]:
//!   stroke_index (k), stroke_t1, stroke_t2 [s], P_B_per_stroke [m/s], Pi_mean_per_stroke [m/s],
//!   bar_stalled_per_stroke (fraction of its steps), bar_travel_per_stroke [m].
//! The time means are analysis::time_mean, the same trapezoid integral as P_B's.
#include <io/summary.hpp>

#include <analysis/mixing.hpp>

#include <string>
#include <vector>

namespace granmix {

struct Scene;

//! A scalar result of a run, as /summary stores it.
struct RunResultField {
  const char* name;     //!< the /summary attribute
  const char* unit;     //!< SI ("m/s", "1", "m", "s")
  const char* meaning;  //!< for the tables' documentation
};

//! P_B, its parts and the scalars above, in the order the study's tables show them (P_B and its
//! x, y, z parts and P_B_without_stroke_ends are written by write_timeseries_summary).
const std::vector<RunResultField>& run_result_fields();

//! The scalars and arrays above from path's /timeseries rows (P_B's window: p.t1, p.t2).
//! Throws IoError for an unreadable file.
SummaryAttributes run_results(const std::string& path, const Scene& scene, const analysis::TimeAverage& p);

}  // namespace granmix
