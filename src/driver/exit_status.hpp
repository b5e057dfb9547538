#pragma once
//! The exit statuses of the granmix command (apps/granmix.cpp), which the study reads back from
//! its runs: 3 is the one a rerun of the same scene and binary meets again (the engine is
//! deterministic), so the study does not retry it unasked.
namespace granmix {

constexpr int kExitOk = 0;
constexpr int kExitError = 1;             //!< output, I/O or another error
constexpr int kExitBadInput = 2;          //!< a bad scene, option or file: nothing ran
constexpr int kExitSimulationFailed = 3;  //!< the engine stopped the run (the guard, an unstable step)

}  // namespace granmix
