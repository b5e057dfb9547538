#pragma once
//! The error the engine raises when its stability guard trips (the CLI maps it to exit 3).
#include <granmix/types.hpp>

#include <cstdint>
#include <stdexcept>
#include <string>

namespace granmix {

//! Device error found by check_errors(): the flag bits and the largest offending ids.
struct EngineError : std::runtime_error {
  int flags;
  GlobalId nonfinite_id = -1, outside_id = -1, overlap_id = -1, speed_id = -1;
  real worst_overlap = 0;  //!< largest overlap / reduced radius seen (overlap trips)
  real speed = 0;          //!< speed of speed_id at the end of the advance [m/s] (speed trips)
  std::int64_t step = 0;   //!< the step count when the error was raised
  real time = 0, dt = 0;   //!< [s]
  real suggested_dt = 0;
  EngineError(const std::string& what, int f) : std::runtime_error(what), flags(f) {}
};

}  // namespace granmix
