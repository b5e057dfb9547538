#pragma once
//! `granmix study STUDY.toml`: one settled bed, then every run of the study from it, as child
//! processes of this granmix binary, a summary table and the figures.
//!
//! Layout of the output folder DIR:
//!   bed.h5, bed.done          the settled bed (`granmix run --settle-only`) and its marker
//!   bed.checkpoint.h5         the settled bed's full state with its contact history, at t = 0:
//!                             every run starts from it (`granmix run --initial-checkpoint`, which re-settles
//!                             a run whose forces at rest differ: scene/initial_state.hpp)
//!   runs/NAME.h5, NAME.done   one output per distinct run, and its completion marker
//!   runs/NAME.failed          the last attempt failed (exit status, wall time); gone on success
//!   logs/NAME.log             stdout + stderr of each child (bed.log for the settle)
//!   logs/slurm/               the Slurm jobs' own logs (--emit-slurm)
//!   .claims/NAME.lock         flock of the process working on NAME (run_claim.hpp; the bed: .bed)
//!   .partial/NAME/ATTEMPT/    where one attempt's child writes; renamed into runs/ on success
//!   summary.csv               one row per distinct run (see write_summary_csv)
//!   figures.toml, figures/    what the plot script was asked for, and what it drew
//!
//! Resuming. A run is first claimed (run_claim.hpp: a run claimed by another process, e.g. a
//! Slurm task, is left to it). Its child writes into .partial/NAME/ATTEMPT/ and its output is
//! moved into runs/ only when it exited 0 and the file has /summary P_B; then NAME.done is
//! written (atomically, by rename) with the run's fingerprint, its wall time and exit status.
//! A later invocation skips a run whose marker exists, whose fingerprint matches and whose
//! output opens and has /summary P_B; anything else (interrupted, failed, truncated, changed
//! in the study file) is run again from the bed. The fingerprint is a hash of the resolved
//! scene (every key, with output.file left out), of the bed's fingerprint and of how a run
//! starts from the bed (kRunStart in study_job.cpp), so that thread
//! counts and folders do not matter but any physics change does.
//!
//! Modes besides the whole study: --settle-only (the bed only), --only NAME (one run from the
//! settled bed), --collect-only (nothing run: summary.csv, figures and the unfinished runs
//! from what is on disk), --print-unfinished (for the Slurm script's submit step), and
//! --emit-slurm (slurm_script.hpp). All of them share the markers and claims above, so any
//! mix of them on one folder, at the same time, is safe.
//!
//! Duplicates: runs whose resolved scenes are identical (e.g. the mu = 0.5 base run of every
//! sweep) run once, under the first name; the other names are aliases that figures may use.
#include "study/study_file.hpp"

#include <ostream>
#include <string>
#include <vector>

namespace granmix::study {

struct StudyOptions {
  std::string study_file;
  std::string out_dir;                 //!< empty: "study_<name>" in the working directory
  int jobs = 1;                        //!< runs at a time
  int threads_per_job = 1;             //!< --threads of each run and of the settle
  std::vector<std::string> overrides;  //!< --set for the settle and every run (after [study] set)
  std::string emit_slurm;              //!< write this Slurm script instead of running
  std::vector<std::string> slurm;      //!< --slurm KEY=VALUE (after the study file's [slurm])
  bool no_figures = false;             //!< skip the plot script
  bool settle_only = false;            //!< only settle the bed (the Slurm settle job)
  std::string only;                    //!< only this run (a name or an alias), from the settled bed
  bool collect_only = false;           //!< run nothing: summary.csv, figures, unfinished runs
  bool print_unfinished = false;       //!< print "settle"/"settled", the unfinished array indices, "runs HASH"
};

//! One distinct run as the study will execute it.
struct PlannedRun {
  std::string name;
  std::vector<std::string> aliases;   //!< other names with the identical scene
  std::vector<std::string> run_args;  //!< after "granmix run": scene file and --set options
  std::string fingerprint;            //!< hex hash (see above)
  std::string scene_toml;             //!< the resolved scene (output.file left out)
};

struct StudyPlan {
  StudySpec spec;
  std::string out_dir;  //!< absolute
  std::string granmix;  //!< this binary (absolute)
  std::vector<std::string> settle_args;
  std::string bed_fingerprint;
  std::vector<PlannedRun> runs;             //!< distinct runs, in study order
  std::vector<std::string> parameter_keys;  //!< every scene key some run overrides (CSV columns)
};

//! Everything checked before any work: the study file, the scene and every run's overrides
//! (InputError naming the key). No files are written.
StudyPlan plan_study(const StudyOptions& options);

//! A hash of the distinct runs' names in order: what the Slurm script's array indices mean.
std::string plan_runs_fingerprint(const StudyPlan& plan);

//! The whole subcommand; progress lines on out. Returns 0 when every run finished (with
//! --only: that run; --settle-only: the bed) and the figures were drawn, 1 when a run, the
//! bed or the plot script failed or a run is unfinished (the CSV is written anyway), 128 +
//! signal when stopped by SIGINT/SIGTERM. Throws InputError for bad input.
int run_study(const StudyOptions& options, std::ostream& out);

}  // namespace granmix::study
