#pragma once
//! A plain pool of child processes: up to `jobs` commands at a time, each started with
//! posix_spawn in its own process group (so a Ctrl-C reaches the pool, which forwards it once,
//! instead of every child at the same moment), stdout and stderr into one log file per command.
#include <functional>
#include <string>
#include <vector>

namespace granmix::study {

struct Command {
  std::string label;              //!< for progress lines and callbacks
  std::vector<std::string> argv;  //!< argv[0] is the program (a path; no PATH search)
  std::string log_file;           //!< stdout + stderr of the child
  bool append_log = false;        //!< append (a resumed run keeps its earlier attempts' log) instead of truncating
  //! An open file the child shares (its claim, RunClaim::fd: a flock held by the child too stays
  //! held while a child outlives the pool, so that no other process takes up the same run); -1: none.
  int shared_fd = -1;
};

struct Outcome {
  int exit_status = -1;  //!< exit code, or 128 + signal when a signal ended the child
  double wall_seconds = 0;
};

//! Runs every command, at most `jobs` at once, in the given order. on_start / on_finish are
//! called in this process (not concurrently). Stops starting new commands once stop_signal()
//! (driver/stop_signal.hpp) is set, forwards that signal to the running children and waits
//! for them. Returns the outcomes in the commands' order (exit_status -1: never started).
std::vector<Outcome> run_pool(const std::vector<Command>& commands, int jobs,
                              const std::function<void(std::size_t)>& on_start,
                              const std::function<void(std::size_t, const Outcome&)>& on_finish);

//! One command, waited for (the same rules).
Outcome run_one(const Command& command);

}  // namespace granmix::study
