#pragma once
//! Progress of one phase of a run (settling, the main loop) on stderr.
//! On a terminal: one line redrawn in place with '\r' (at most 4 times a second): a bar,
//! simulated time / total, steps per second, estimated time left. Elsewhere (a log file, CI):
//! a plain line each time another 10% of the simulated time is done, or after 30 s of wall
//! time without one.
#include <chrono>
#include <cstdint>
#include <ostream>
#include <string>

namespace granmix {

//! "12.3 s", "3 min 12 s", "1 h 02 min".
std::string format_duration(double seconds);

class Progress {
 public:
  //! out == nullptr: silent. total_time and total_steps: the phase's full extent.
  Progress(std::ostream* out, bool terminal, std::string label, double total_time, std::int64_t total_steps);
  //! t: simulated time reached in this phase; steps: steps done in it.
  void update(double t, std::int64_t steps);
  //! The last line (ends the redrawn line on a terminal); says why if stopped early.
  void finish(double t, std::int64_t steps, const std::string& note = "");
  //! Wall time since construction [s].
  double elapsed() const;

 private:
  std::string line(double t, std::int64_t steps) const;
  using clock = std::chrono::steady_clock;
  std::ostream* out_;
  bool terminal_;
  std::string label_;
  double total_time_;
  std::int64_t total_steps_;
  clock::time_point start_, last_print_;
  int next_decile_ = 1;
};

}  // namespace granmix
