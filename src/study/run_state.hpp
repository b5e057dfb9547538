#pragma once
//! Where each run of a study stands, as summary.csv's `state` column says it.
#include "study/marker.hpp"

namespace granmix::study {

enum class RunState {
  not_run,  //!< not started (stopped first, or not selected)
  ran,      //!< finished by this command
  skipped,  //!< finished before this command
  failed,   //!< its last attempt failed or was stopped (its marker says how); resumable
  running,  //!< another process works on it now (it holds the claim)
  waiting,  //!< a continuation whose base has not finished here
};

inline const char* state_text(RunState s) {
  switch (s) {
    case RunState::ran:
      return "ran";
    case RunState::skipped:
      return "skipped";
    case RunState::failed:
      return "failed";
    case RunState::running:
      return "running";
    case RunState::waiting:
      return "waiting";
    case RunState::not_run:
      break;
  }
  return "not run";
}

inline bool is_finished(RunState s) { return s == RunState::ran || s == RunState::skipped; }

struct RunStatus {
  RunState state = RunState::not_run;
  Marker marker;  //!< of the finished or failed run
};

}  // namespace granmix::study
