#pragma once
//! `granmix study STUDY.toml`: one settled bed, then every run of the study from it, as child
//! processes of this granmix binary (up to --jobs at a time), the tables and the figures.
//!
//! The parts, one concept each: the study file (study_file.hpp), what it plans (settings,
//! ensemble members, continuations, identities: study_plan.hpp), the folder and what its files
//! say (study_folder.hpp, marker.hpp), claims (run_claim.hpp), one resumable attempt at a run
//! (run_attempt.hpp), the children (process_pool.hpp), the tables (summary_table.hpp, with the
//! members' statistics of ensemble_statistics.hpp), the figures (figure_manifest.hpp,
//! plot_script.hpp), Slurm (slurm_script.hpp, unfinished_report.hpp).
//!
//! Modes besides the whole study: --settle-only (the bed only), --only NAME ... (those runs
//! from the settled bed), --collect-only (nothing run: the tables, figures and the unfinished
//! runs from what is on disk), --print-unfinished (for the Slurm script's submit step), and
//! --emit-slurm. All of them share the markers and claims, so any mix of them on one folder, at
//! the same time, is safe.
#include "study/study_options.hpp"
#include "study/study_plan.hpp"

#include <ostream>

namespace granmix::study {

//! The whole subcommand; progress lines on out. Returns 0 when every run finished (with
//! --only: those runs; --settle-only: the bed) and the figures were drawn, 1 when a run, the
//! bed or the plot script failed or a run is unfinished (the tables are written anyway), 128 +
//! signal when stopped by SIGINT/SIGTERM. Throws InputError for bad input.
int run_study(const StudyOptions& options, std::ostream& out);

}  // namespace granmix::study
