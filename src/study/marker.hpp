#pragma once
//! The marker files of a study folder: bed.done, runs/NAME.done, runs/NAME.failed and a run's
//! .partial/NAME/run/started. A marker is "key=value" lines (unknown keys are ignored, so an
//! older granmix reads a newer marker), written to a temporary name and renamed: it is whole
//! or absent, whoever else writes one.
//!   fingerprint   the run's identity when it ran (a hash of its resolved scene, the bed and how
//!                 it starts: study_plan.hpp); bed.done: the settled state's hash
//!   bed           the bed's fingerprint the run started from (bed.done's)
//!   start         how it started: "bed" or "continues <the base run's fingerprint>"
//!   wall_seconds  the child's wall time, all its attempts together
//!   exit_status   0, or how the last attempt ended (128 + signal when a signal ended it)
//!   resumed       the simulated times [s] its attempts resumed from, comma-separated ("" none)
//!   stem          (started only) the output's stem in the work folder
//! A `started` marker (run_attempt.hpp) has fingerprint, bed, start, stem and the attempts' wall
//! time and resume points so far.
#include <cmath>
#include <optional>
#include <string>

namespace granmix::study {

struct Marker {
  std::string fingerprint, bed, start;
  double wall_seconds = NAN;
  int exit_status = -1;
  std::string resumed;
  std::string stem;
};

//! The marker at path; nothing when absent or damaged (a number that does not read).
std::optional<Marker> read_marker(const std::string& path);
//! Writes it by a temporary name and a rename. Throws IoError.
void write_marker(const std::string& path, const Marker& marker);

}  // namespace granmix::study
