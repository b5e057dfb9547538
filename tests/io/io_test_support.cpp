#include "io_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

namespace granmix::iotest {

ScratchDir::ScratchDir() {
  const char* base = std::getenv("TMPDIR");
  std::string pattern = std::string(base != nullptr && base[0] != '\0' ? base : "/tmp") + "/granmix-io-XXXXXX";
  if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed for " + pattern);
  dir_ = pattern;
}

ScratchDir::~ScratchDir() {
  if (std::getenv("GRANMIX_IO_KEEP") == nullptr) {
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }
}

const std::vector<std::string> kColumns{"t", "kinetic_energy", "rotational_energy", "max_overlap_ratio", "bar_x"};

RunAttributes test_attributes() {
  RunAttributes a;
  a.scene = "[box]\nsize = [0.1, 0.2, 0.1]\n";
  a.version = "0.1.0";
  a.backend = "serial";
  a.threads = 3;
  a.dt = 2.5e-6;
  return a;
}

HostParticles synthetic_store(int n, int s) {
  std::vector<int> order(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) order[static_cast<std::size_t>(k)] = k;
  std::mt19937 rng(static_cast<unsigned>(1234 + s));
  std::shuffle(order.begin(), order.end(), rng);
  HostParticles store(n);
  for (int i = 0; i < n; ++i) {
    const int k = order[static_cast<std::size_t>(i)];
    const double kd = k;
    store.gid(i) = 3 * k + 11;
    store.x(i, 0) = kd + 0.125 * s;
    store.x(i, 1) = 2 * kd;
    store.x(i, 2) = -3 * kd;
    store.v(i, 0) = -kd;
    store.v(i, 1) = s;
    store.v(i, 2) = 0.5 * kd;
    store.w(i, 0) = 0.25 * kd;
    store.w(i, 1) = -s;
    store.w(i, 2) = 1.0;
    store.radius(i) = 0.001 * (1 + k % 3);
  }
  return store;
}

double synthetic_time(int s) { return 0.5 * s; }

std::vector<double> synthetic_row(int i) {
  const double d = i;
  return {0.25 * d, d * d, 1.0 / (d + 1), 0.01 * d, -d};
}

void write_synthetic_file(const std::string& path, int snapshots, int n, int rows, const OutputOptions& options) {
  OutputFile out = OutputFile::create(path, test_attributes(), kColumns, options);
  int row = 0;
  for (int s = 0; s < snapshots; ++s) {
    const int until = rows * (s + 1) / std::max(snapshots, 1);
    for (; row < until; ++row) out.append_row(synthetic_row(row));
    out.write_snapshot(synthetic_time(s), synthetic_store(n, s));
  }
  for (; row < rows; ++row) out.append_row(synthetic_row(row));
  out.close();
}

bool have_h5py() { return std::string(GRANMIX_IO_PYTHON).size() > 0; }

bool in_ci() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && std::string(ci) == "true";
}

bool h5py_or_ci_failure() {
  if (have_h5py()) return true;
  if (in_ci())
    ADD_FAILURE() << "no python3 with h5py found at configure time (GRANMIX_H5PY_PYTHON): CI=true requires the "
                     "independent reader (install python3-h5py, or set GRANMIX_H5PY_PYTHON)";
  return false;
}

int run_h5py_check(const std::string& path, int snapshots, int n, int rows, bool synthetic, std::string* messages) {
  const std::string log = path + ".check.log";
  std::ostringstream cmd;
  cmd << "'" << GRANMIX_IO_PYTHON << "' '" << GRANMIX_IO_CHECK_SCRIPT << "' '" << path << "' --snapshots " << snapshots
      << " --particles " << n << " --rows " << rows << (synthetic ? " --synthetic" : "") << " 2>'" << log << "'";
  const int status = std::system(cmd.str().c_str());
  if (messages != nullptr) *messages = read_file(log);
  std::remove(log.c_str());
  if (status == -1 || !WIFEXITED(status)) return -1;
  return WEXITSTATUS(status);
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

void write_file(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

int crash_child_main(const std::string& path, int ready_fd) {
  OutputOptions options;
  options.rows_per_block = 4;
  OutputFile out = OutputFile::create(path, test_attributes(), kColumns, options);
  int row = 0;
  for (int s = 0; s < 3; ++s) {
    for (int k = 0; k < 3; ++k) out.append_row(synthetic_row(row++));
    out.write_snapshot(synthetic_time(s), synthetic_store(20, s));
  }
  // 9 rows are on disk. Five more: the fourth fills a block (written and flushed: 13 rows),
  // the fifth stays buffered in memory and dies with the process.
  for (int k = 0; k < 5; ++k) out.append_row(synthetic_row(row++));
  const char ready = 'R';
  if (::write(ready_fd, &ready, 1) != 1) return 3;
  for (;;) ::pause();  // the parent kills us with SIGKILL: no destructor, no close
}

}  // namespace granmix::iotest
