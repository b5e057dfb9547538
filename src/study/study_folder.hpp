#pragma once
//! What a study folder holds for one plan, every path of it, and what its files say.
//!
//!   bed.h5, bed.done          the settled bed (`granmix run --settle-only`) and its marker, whose
//!                             fingerprint is a hash of the settled state itself (x, v, w, r, id):
//!                             a bed settled again elsewhere, bitwise the same, keeps every run valid
//!   bed.checkpoint.h5         its full state with contact history, at t = 0: every run starts from it
//!   runs/NAME.h5, NAME.done   a finished run's output and its marker (marker.hpp)
//!   runs/NAME.checkpoint.h5   its end checkpoint (what a continuation restarts from)
//!   runs/NAME.failed          the last attempt failed (exit status, wall time); gone on success
//!   results/NAME.h5           the finished run's results: /summary, its /timeseries every
//!                             results_copy.hpp's stride, the snapshots the study's particle
//!                             figures show; what summary.csv and the figures are made from, and
//!                             small enough to keep in a repository
//!   logs/NAME.log             the child's stdout + stderr, every attempt (bed.log for the settle)
//!   .claims/NAME.lock         flock of the process working on NAME (run_claim.hpp; the bed: .bed)
//!   .partial/NAME/run/        the run's work folder while it is unfinished: its output and
//!                             checkpoints as the child writes them, and `started` (its
//!                             fingerprint and output stem); what a stopped run resumes from
//!   .partial/NAME/ATTEMPT/    the same, for an attempt whose claim could not be checked (no flock)
//!   summary.csv, strokes.csv  summary_table.hpp
//!   figures.toml, figures/    what the plot script was asked for, and what it drew
//!
//! Finished: a run is finished when its marker says exit 0, it started from this bed (and a
//! continuation from its base's finished output), and its output (results/ or runs/) has
//! /summary P_B and a recorded scene that today's granmix reads as the planned one.
#include "study/marker.hpp"
#include "study/run_claim.hpp"
#include "study/study_plan.hpp"

#include <optional>
#include <string>

namespace granmix::study {

class StudyFolder {
 public:
  explicit StudyFolder(const StudyPlan& plan) : plan_(plan), dir_(plan.out_dir) {}

  const std::string& dir() const { return dir_; }
  std::string bed() const { return dir_ + "/bed.h5"; }
  std::string bed_checkpoint() const { return dir_ + "/bed.checkpoint.h5"; }
  std::string bed_marker() const { return dir_ + "/bed.done"; }
  std::string output(std::size_t run) const { return dir_ + "/runs/" + name(run) + ".h5"; }
  std::string end_checkpoint(std::size_t run) const { return dir_ + "/runs/" + name(run) + ".checkpoint.h5"; }
  std::string done_marker(std::size_t run) const { return dir_ + "/runs/" + name(run) + ".done"; }
  std::string failed_marker(std::size_t run) const { return dir_ + "/runs/" + name(run) + ".failed"; }
  std::string results(std::size_t run) const { return dir_ + "/results/" + name(run) + ".h5"; }
  std::string log(const std::string& name) const { return dir_ + "/logs/" + name + ".log"; }
  std::string summary_csv() const { return dir_ + "/summary.csv"; }
  std::string strokes_csv() const { return dir_ + "/strokes.csv"; }
  //! The work folder of NAME (the bed: kBedClaim) under this claim: the resumable one when the
  //! claim is held, this attempt's own otherwise.
  std::string work_dir(const std::string& name, const RunClaim& claim) const;

  //! The settled bed's fingerprint when the bed is settled for this plan; nothing otherwise.
  std::optional<std::string> bed_fingerprint() const;
  //! The marker of a run finished for this plan (see above); nothing otherwise.
  std::optional<Marker> finished(std::size_t run) const;
  //! The marker of the last attempt at this run, when it failed (and the plan did not change).
  std::optional<Marker> failed(std::size_t run) const;
  //! results/ when it is there, else runs/: what the run's results are read from.
  std::string result_file(std::size_t run) const;
  //! Whether file is an output (or results copy) of this plan's run: its recorded scene, read by
  //! today's granmix, is the planned one.
  bool holds_run(std::size_t run, const std::string& file) const {
    return records_scene(file, plan_.runs[run].scene_toml);
  }

  //! Before a fresh start: what the run left earlier is stale (other attempts' folders too,
  //! unless the claim could not be checked: then another attempt may be writing in its own).
  void clear_work(const std::string& name, const RunClaim& claim) const;
  //! After the files moved into place.
  void remove_work(const std::string& name, const RunClaim& claim) const;

 private:
  const std::string& name(std::size_t run) const { return plan_.runs[run].name; }
  //! Whether the resolved scene recorded in an output file is, read by today's granmix, planned.
  bool records_scene(const std::string& file, const std::string& planned) const;

  const StudyPlan& plan_;
  std::string dir_;
};

//! The bed's name among the claims and work folders: a run name cannot start with '.'.
inline constexpr const char* kBedClaim = ".bed";

//! The fingerprint of a settled bed: a hash of its state (bed.h5's last snapshot). Throws IoError.
std::string settled_state_fingerprint(const std::string& bed_file);

}  // namespace granmix::study
