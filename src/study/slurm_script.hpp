#pragma once
//! The Slurm script of a study (`granmix study --emit-slurm FILE`). Every job of it calls this
//! granmix binary's `study` subcommand on the same study file and folder, so a job on a
//! cluster does exactly what a direct `granmix study` does for that part (the same output
//! check before NAME.done, the same claims, the same logs), and the script holds no logic of
//! its own beyond submitting:
//!
//!   bash FILE / sbatch FILE   submit what is left to do (print_unfinished): a settle job when
//!                             the bed is not settled; an array of the unfinished runs only
//!                             (afterok on the settle, --kill-on-invalid-dep=yes, so a failed
//!                             settle ends the array instead of leaving it pending); a collect
//!                             job (afterany on the array) that writes summary.csv and the
//!                             figures and names the failed runs without rerunning them.
//!                             The continuations ([[run]] continues) are a second array,
//!                             afterany on the first. Under sbatch this runs as a short job of
//!                             its own. Each job execs granmix, which gets Slurm's SIGTERM
//!                             (--signal=B:TERM@[slurm] signal seconds before the time limit)
//!                             and stops its runs with a checkpoint: the next submission
//!                             resumes them.
//!   FILE settle | task | collect   one job's work (task: the run of $SLURM_ARRAY_TASK_ID)
//!
//! Site settings ([slurm], --slurm) go into the #SBATCH header of every job, setup lines
//! before anything else runs.
#include "study/study_options.hpp"
#include "study/study_plan.hpp"

#include <string>

namespace granmix::study {

std::string slurm_script(const StudyPlan& plan, const StudyOptions& options);

}  // namespace granmix::study
