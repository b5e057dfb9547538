#pragma once
//! The question the Slurm script's submit step asks (`granmix study --print-unfinished`) and its
//! answer's format, both sides in one place: the C++ writes it, the script reads it with the
//! shell lines of unfinished_report_reader(). Four lines:
//!   settle | settled    whether the bed must be settled first
//!   I,J,...             array indices of the unfinished runs from the bed (not running now)
//!   K,L,...             array indices of the unfinished continuations (they wait for their bases)
//!   runs HASH           plan_runs_fingerprint: what the indices mean (the script was written for it)
#include <ostream>
#include <string>

namespace granmix::study {

struct UnfinishedReport {
  bool settled = false;
  std::string runs, continuations;  //!< comma-separated indices
  std::string plan_hash;
};

void print_unfinished_report(std::ostream& out, const UnfinishedReport& report);

//! Bash lines that read the report from the variable $todo into $bed, $tasks, $continuations, $plan.
std::string unfinished_report_reader();

}  // namespace granmix::study
