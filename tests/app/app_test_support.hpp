#pragma once
// Shared helpers of the app tests: a scratch folder per test and running the granmix binary.
#include <string>
#include <vector>

namespace granmix::apptest {

//! The options of a small, quick paper-scene run (200 particles, 0.02 s settling, 0.05 s).
extern const std::vector<std::string> kSmallRun;

//! A fresh folder named after the running test, under the build folder.
std::string scratch_dir();

struct Result {
  int rc = -1;  //!< exit status (-1: did not exit normally)
  std::string out, err;
};
//! Runs build/apps/granmix with args, stdout and stderr captured, in folder cwd.
Result run_granmix(const std::vector<std::string>& args, const std::string& cwd = ".");

void write_text(const std::string& path, const std::string& text);
std::string read_text(const std::string& path);

//! Starts build/apps/granmix with args in folder cwd without waiting; stdout and stderr go to
//! the files out_path and err_path. Returns the child's pid.
int spawn_granmix(const std::vector<std::string>& args, const std::string& cwd, const std::string& out_path,
                  const std::string& err_path);
//! Waits for a child (at most timeout_s, then kills it with SIGKILL). rc: exit status, or
//! -signal when a signal ended it (-9 after a timeout: *timed_out is set).
int wait_child(int pid, double timeout_s, bool* timed_out = nullptr);

//! Whether this build of granmix has the OpenMP backend: its `granmix info` line
//! "backends: serial openmp ..." names it (a Serial-only build refuses --threads 2).
bool granmix_has_openmp();

//! A numeric attribute of the group /summary of a granmix file (NaN when missing).
double summary_attribute(const std::string& path, const std::string& name);
//! A string attribute of /summary ("" when missing).
std::string summary_string(const std::string& path, const std::string& name);

}  // namespace granmix::apptest
