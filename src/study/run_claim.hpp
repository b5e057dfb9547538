#pragma once
//! One process's claim on one run of a study folder (or on its bed), so that a direct
//! `granmix study`, a Slurm array task, a resubmitted task and a collect never work on the
//! same run at once.
//!
//! A claim is an exclusive flock(2) on DIR/.claims/NAME.lock, taken without waiting and held
//! until the claim is destroyed; the kernel drops it when the process ends in any way (even
//! SIGKILL or a node's job teardown), so a stale lock cannot block a resubmission. A run's child
//! shares the lock (Command::shared_fd): a child that outlives its study (the study killed
//! alone) keeps its run claimed until it ends, and the next study completes what it left. On a file
//! system without flock (it answers ENOLCK, ENOTSUP, EINVAL) the claim is granted unchecked:
//! each attempt still writes in its own folder (attempt_dir), so two attempts never write
//! the same file, and the finished output arrives in runs/ by rename.
#include <string>

namespace granmix::study {

class RunClaim {
 public:
  enum class State { held, busy, unchecked };

  //! Tries to claim NAME in the study folder dir (creates dir/.claims).
  RunClaim(const std::string& dir, const std::string& name);
  ~RunClaim();
  RunClaim(RunClaim&& other) noexcept;
  RunClaim& operator=(RunClaim&&) = delete;
  RunClaim(const RunClaim&) = delete;
  RunClaim& operator=(const RunClaim&) = delete;

  State state() const { return state_; }
  //! held or unchecked: this process may run it.
  bool granted() const { return state_ != State::busy; }
  //! The lock file's descriptor (-1 without one): a child that inherits it holds the claim too.
  int fd() const { return fd_; }

 private:
  int fd_ = -1;
  State state_ = State::busy;
};

//! Whether a claim on NAME is held now, by another process or by another RunClaim of this one
//! (a probe: takes and drops the lock).
bool claimed_elsewhere(const std::string& dir, const std::string& name);

//! This attempt's own name, "<host>-<pid>": the folder .partial/NAME/<attempt>/ and the
//! temporary names of files renamed into place.
const std::string& attempt_id();

}  // namespace granmix::study
