#pragma once
//! One attempt at one run of a study, resumable: how it starts and how it ends.
//!
//! A run works in its work folder (StudyFolder::work_dir: .partial/NAME/run/ under a held
//! claim). Before its first attempt the folder is cleared and `started` is written (the run's
//! fingerprint, its output stem); the child writes its output and its checkpoints there (every
//! output.checkpoint_interval, and on SIGTERM/SIGINT). The next attempt, after a stop of any
//! kind (SIGTERM: a Slurm time limit; SIGKILL; the loss of the machine), finds
//!   - `started` from the same bed (a continuation: the same base) and a readable checkpoint
//!     whose scene today's granmix reads as the planned one (so a newer granmix, with new keys
//!     at their defaults, resumes an older one's run): it resumes,
//!     `granmix run --restart` of that checkpoint, which cuts the output back to the
//!     checkpoint's row and continues it bit for bit (driver/restart.hpp); the study's log
//!     names the run and the time it resumed from;
//!   - the same with the checkpoint at the run's end and the output without /summary (stopped
//!     while finishing): it writes /summary from the rows, nothing is run again;
//!   - `started` of another bed or base, or a checkpoint of another scene (the study file
//!     changed the run): it starts again, and says so;
//!   - anything else: it starts from the bed (a continuation: from copies of its base's output
//!     and end checkpoint, restarted to its longer time.duration).
//! A run whose claim could not be checked (no flock) works in a folder of its own attempt and
//! never resumes: another attempt may be writing the same run.
#include "study/process_pool.hpp"
#include "study/run_claim.hpp"
#include "study/study_folder.hpp"
#include "study/study_plan.hpp"

#include <optional>
#include <string>

namespace granmix::study {

struct Attempt {
  enum class Kind {
    fresh,     //!< from the bed
    resume,    //!< --restart of its own checkpoint
    complete,  //!< it had finished: only /summary and the moves are left
    blocked,   //!< a continuation whose base's end checkpoint is not in the folder
  } kind = Kind::fresh;
  Command command;  //!< fresh, resume
  std::string work_dir;
  std::string stem;  //!< the output's stem in the work folder
  std::string note;  //!< the study log's line about it (resumed from, started again, blocked)
  Marker started;    //!< the work folder's marker: fingerprint, stem, the attempts so far
};

//! Prepares run's next attempt under claim (held or unchecked), from the bed of bed_fingerprint.
Attempt prepare_attempt(const StudyPlan& plan, const StudyFolder& folder, std::size_t run, const RunClaim& claim,
                        const std::string& bed_fingerprint, int threads);

//! When the attempt's child starts: its `started` marker (with the resume point) in the work folder.
void begin_attempt(const RunClaim& claim, const Attempt& attempt);

//! After the attempt's child ended with outcome (nothing for Kind::complete): when its output has
//! /summary P_B, moves the output and end checkpoint into runs/, writes results/NAME.h5 and the
//! done marker, clears the work folder and returns the marker; otherwise keeps the work folder
//! for the next attempt (the attempts' wall times and resume points in `started`), writes the
//! failed marker and returns nothing.
std::optional<Marker> end_attempt(const StudyPlan& plan, const StudyFolder& folder, std::size_t run,
                                  const RunClaim& claim, Attempt& attempt, const std::optional<Outcome>& outcome);

//! The times [s] at which the snapshots kept in a run's results copy were asked for: those of
//! the study's particles figures that show this run.
std::vector<double> results_snapshot_times(const StudyPlan& plan, std::size_t run);

}  // namespace granmix::study
