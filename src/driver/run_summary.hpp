#pragma once
//! What `granmix run` reports at its end.
#include <cstddef>
#include <cstdint>
#include <ostream>
#include <string>

namespace granmix {

struct RunSummary {
  std::string output;
  std::string checkpoint;             //!< the last checkpoint written ("" if none)
  int signal = 0;                     //!< SIGINT/SIGTERM that stopped the run early (0: ran to the end)
  bool interrupted_settling = false;  //!< the signal came while settling: no checkpoint
  std::int64_t start_step = 0;        //!< step the main loop started from (a restart's checkpoint)
  bool has_p_b = false;               //!< /summary written
  double p_b = 0;                     //!< its P_B [m/s]
  int particles = 0;
  std::int64_t settle_steps = 0, steps = 0;
  double t_end = 0;
  std::size_t rows = 0, snapshots = 0;
  double wall_seconds = 0;      //!< from RunJob's construction to finish()
  double stepping_seconds = 0;  //!< inside Simulation::advance
};
//! Wall time, steps, particle-steps per second, the output and how to look at it.
void print_summary(std::ostream& out, const RunSummary& s);

}  // namespace granmix
