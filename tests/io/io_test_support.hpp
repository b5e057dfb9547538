#pragma once
//! Shared helpers of the granmix_io tests: scratch folders, the synthetic particle store and
//! timeseries rows (whose values check_output.py recomputes), and the h5py check runner.
#include <io/output_file.hpp>

#include <string>
#include <vector>

namespace granmix::iotest {

//! A fresh folder under $TMPDIR (or /tmp), removed at scope end unless GRANMIX_IO_KEEP is set.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  std::string file(const std::string& name) const { return dir_ + "/" + name; }
  const std::string& path() const { return dir_; }

 private:
  std::string dir_;
};

extern const std::vector<std::string> kColumns;  //!< the five required timeseries columns

RunAttributes test_attributes();

//! Store of n particles for snapshot s, in a shuffled storage order (seeded by s). Particle k
//! has id 3k + 11, x = (k + s/8, 2k, -3k), v = (-k, s, k/2), w = (k/4, -s, 1), r = 0.001 (1 + k%3).
HostParticles synthetic_store(int n, int s);
double synthetic_time(int s);  //!< 0.5 s
//! Timeseries row i: t = i/4, kinetic_energy = i^2, rotational_energy = 1/(i+1),
//! max_overlap_ratio = i/100, bar_x = -i.
std::vector<double> synthetic_row(int i);

//! Writes `snapshots` synthetic snapshots of n particles and `rows` rows, spread over them.
void write_synthetic_file(const std::string& path, int snapshots, int n, int rows, const OutputOptions& options = {});

//! True where the h5py interpreter was found at configure time.
bool have_h5py();
//! CI=true in the environment (set by .ci/run, and by most CI services).
bool in_ci();
//! have_h5py(); without h5py, under CI=true, also a test failure (a skipped independent check
//! must not pass as a check in CI).
bool h5py_or_ci_failure();
//! Runs check_output.py on path; returns its exit status and fills messages with its stderr.
int run_h5py_check(const std::string& path, int snapshots, int n, int rows, bool synthetic, std::string* messages);

std::string read_file(const std::string& path);
void write_file(const std::string& path, const std::string& bytes);

//! Entry of the crash-test child process (see test_crash.cpp): writes three snapshots and
//! more rows, reports on ready_fd, and waits to be killed.
int crash_child_main(const std::string& path, int ready_fd);

}  // namespace granmix::iotest
