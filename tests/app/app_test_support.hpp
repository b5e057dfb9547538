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

}  // namespace granmix::apptest
