#pragma once
//! The study's tables, each from one list of columns (summary_columns, stroke_columns), written
//! by rename (a reader never sees half of one):
//!
//! summary.csv: one row per run (member), and in a study with ensembles one row per setting
//! after its members. Columns:
//!   run          the member's name; a setting row: the setting's
//!   setting, member   (ensembles only) the setting, and the member's ensemble.member ("all": a setting row)
//!   aliases      other names of the same run or setting, ';'-separated
//!   <key>        one per scene key some run overrides: its value
//!   the run's results (driver/run_results.hpp, /summary), velocities in cm/s (`_cm_s`), t1, t2;
//!                a setting row: the mean over its finished members
//!   <result>_sem, _min, _max   (ensembles only) a setting row: the standard error of the mean,
//!                the smallest and the largest over its members (ensemble_statistics.hpp)
//!   members, jammed   (ensembles only) a setting row: finished members, jammed members (P_B below
//!                half the setting's median); a member row: 1 when it jammed
//!   wall_seconds, exit_status, state, resumed_from   (a setting row: the sum, and empty)
//! The figures (apps/scripts/plot.py) read the setting rows by their column names.
//!
//! strokes.csv: one row per complete stroke of every finished run (P_B stroke by stroke, the
//! bar's stall and travel): run, setting, member, stroke, t1, t2, P_B_cm_s, Pi_mean_cm_s,
//! bar_stalled (fraction of the stroke's steps), bar_travel_m.
#include "study/run_state.hpp"
#include "study/study_folder.hpp"
#include "study/study_plan.hpp"

#include <map>
#include <string>
#include <vector>

namespace granmix::study {

//! A finished run's results as /summary has them (run_result_fields, t1, t2; NaN where absent),
//! and its per-stroke arrays.
struct RunResults {
  std::map<std::string, double> value;
  std::map<std::string, std::vector<double>> per_stroke;
};
//! Nothing when the file or its /summary P_B cannot be read.
std::optional<RunResults> read_run_results(const std::string& file);

//! The column names of summary.csv for this plan (the header), in order.
std::vector<std::string> summary_columns(const StudyPlan& plan);

void write_summary_csv(const StudyPlan& plan, const StudyFolder& folder, const std::vector<RunStatus>& status,
                       const std::string& path);
void write_strokes_csv(const StudyPlan& plan, const StudyFolder& folder, const std::vector<RunStatus>& status,
                       const std::string& path);

//! A text file written by a temporary name and a rename. Throws IoError.
void write_whole_file(const std::string& path, const std::string& text);

}  // namespace granmix::study
