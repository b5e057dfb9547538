#pragma once
//! figures.toml: what `granmix study` asks the plot script (apps/scripts/plot.py --manifest)
//! to draw. Paths are relative to the manifest's folder (the study folder), so that a study
//! folder kept elsewhere (a repository's copy of its results/) draws the same.
//!   study = NAME, summary = "summary.csv", ensembles = true|false
//!   [runs]      every name a figure may use (a run, a member, a setting, an alias) -> the results
//!               files of its finished members (one for a run or member)
//!   [settings]  a setting's name or alias -> its row's `run` in summary.csv (the setting rows
//!               with ensembles, the run's row otherwise)
//!   [[figure]]  the study file's figures (name, kind, runs, and per kind: columns, column, x,
//!               row_key, column_key, times)
#include "study/run_state.hpp"
#include "study/study_folder.hpp"
#include "study/study_plan.hpp"

#include <string>
#include <vector>

namespace granmix::study {

std::string figure_manifest(const StudyPlan& plan, const StudyFolder& folder, const std::vector<RunStatus>& status);

}  // namespace granmix::study
