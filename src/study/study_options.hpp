#pragma once
//! The options of `granmix study` (apps/granmix.cpp fills them from the command line).
#include <string>
#include <vector>

namespace granmix::study {

struct StudyOptions {
  std::string study_file;
  std::string out_dir;                 //!< empty: "study_<name>" in the working directory
  int jobs = 1;                        //!< runs at a time
  int threads_per_job = 1;             //!< --threads of each run and of the settle
  std::vector<std::string> overrides;  //!< --set for the settle and every run (after [study] set)
  std::string emit_slurm;              //!< write this Slurm script instead of running
  std::vector<std::string> slurm;      //!< --slurm KEY=VALUE (after the study file's [slurm])
  bool no_figures = false;             //!< skip the plot script
  bool settle_only = false;            //!< only settle the bed (the Slurm settle job)
  //! --only NAME (repeatable): only these runs, from the settled bed; a name is a run, a member
  //! (NAME_mK), an alias, or a setting (all its members).
  std::vector<std::string> only;
  bool collect_only = false;      //!< run nothing: summary.csv, figures, unfinished runs
  bool print_unfinished = false;  //!< the Slurm submit step's question (unfinished_report.hpp)
  //! Run again the runs whose simulation failed (exit status 3: the guard stopped them); without
  //! it they are kept as failed, since the same scene fails the same way again.
  bool retry_failed = false;
};

}  // namespace granmix::study
