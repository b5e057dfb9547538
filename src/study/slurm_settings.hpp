#pragma once
//! Site settings of the Slurm script (`granmix study --emit-slurm`): what a cluster wants in
//! every job's header (time limit, memory, partition, account) and the shell lines a compute
//! node needs before granmix starts (`module load ...`). From the study file's [slurm] table
//! and the command line's `--slurm KEY=VALUE` (which comes after the file's). Each value is
//! checked here, so that a typo is an InputError naming the key (exit 2), not a job that
//! sbatch refuses later.
#include <string>
#include <vector>

namespace granmix::study {

struct SlurmSettings {
  std::string time;       //!< --time: MINUTES, MM:SS, HH:MM:SS, D-HH, D-HH:MM, D-HH:MM:SS
  std::string memory;     //!< --mem: a number with an optional K, M, G or T
  std::string partition;  //!< --partition (a comma-separated list allowed)
  std::string account;    //!< --account
  //! --signal=B:TERM@seconds: Slurm sends the job SIGTERM this long before its time limit, and
  //! the runs stop with a checkpoint that the next submission resumes from.
  int signal_seconds = 300;
  std::vector<std::string> setup;  //!< shell lines run before granmix in every job
};

//! The keys set_slurm_setting takes, for messages: "time, memory, partition, account, setup".
const char* slurm_setting_keys();

//! Sets one key ("time", "memory", "partition", "account", or "setup", which appends a line).
//! where names the key in messages ("slurm.time" or "--slurm time"), origin says where it came
//! from ("in my.toml", "on the command line"). InputError for an unknown key or a bad value.
void set_slurm_setting(SlurmSettings& settings, const std::string& key, const std::string& value,
                       const std::string& where, const std::string& origin);

//! `--slurm KEY=VALUE` of the command line.
void set_slurm_setting_text(SlurmSettings& settings, const std::string& text);

}  // namespace granmix::study
