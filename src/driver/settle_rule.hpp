#pragma once
//! When settling stops, and what it reached.
#include <cstdint>

namespace granmix {

//! When settling stops early: the bed's kinetic energy (translational + rotational) is below
//! energy_fraction * M |g| r_max at two checks in a row, check_interval apart. M |g| r_max is
//! the potential energy of lifting the whole bed by one largest radius, so the threshold scales
//! with the bed; 1e-6 of it means an rms speed of sqrt(2e-6 |g| r_max), 0.55 mm/s for the paper's
//! particles, well below any stirring speed. Without gravity the threshold is 0: settling runs
//! its full time.
struct SettleRule {
  double energy_fraction = 1e-6;
  double check_interval = 0.01;  //!< [s]
};

struct SettleResult {
  std::int64_t steps = 0;
  double time = 0;       //!< settling time used [s]
  double energy = 0;     //!< kinetic + rotational energy at the end [J]
  double threshold = 0;  //!< the rest threshold [J]
  bool at_rest = false;  //!< stopped by the rule (false: ran the full settle time, or no settling)
};

}  // namespace granmix
