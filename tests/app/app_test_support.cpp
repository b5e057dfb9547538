// Helpers of the app tests (see app_test_support.hpp).
#include "app_test_support.hpp"

#include "../spawn_child.hpp"

#include <gtest/gtest.h>

#include <hdf5.h>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <limits>
#include <thread>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace granmix::apptest {

const std::vector<std::string> kSmallRun{"--set",     "particles.count=200",
                                         "--set",     "time.settle=0.02",
                                         "--set",     "time.duration=0.05",
                                         "--set",     "output.snapshot_interval=0.02",
                                         "--threads", "1"};

std::string scratch_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string dir = std::string(GRANMIX_APP_SCRATCH) + "/" + info->test_suite_name() + "." + info->name();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

Result run_granmix(const std::vector<std::string>& args, const std::string& cwd) {
  static int calls = 0;
  std::filesystem::create_directories(GRANMIX_APP_SCRATCH);
  const std::string base =
      std::string(GRANMIX_APP_SCRATCH) + "/capture-" + std::to_string(::getpid()) + "-" + std::to_string(++calls);
  const std::string out_path = base + ".out", err_path = base + ".err";
  const int pid = spawn_granmix(args, cwd, out_path, err_path);
  int status = 0;
  ::waitpid(pid, &status, 0);
  Result r;
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(out_path);
  r.err = read_text(err_path);
  std::filesystem::remove(out_path);
  std::filesystem::remove(err_path);
  return r;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
  if (!f) throw std::runtime_error("cannot write " + path);
}

std::string read_text(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

int spawn_granmix(const std::vector<std::string>& args, const std::string& cwd, const std::string& out_path,
                  const std::string& err_path) {
  std::vector<std::string> argv_text{GRANMIX_EXE};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  const int out_fd = ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int err_fd = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (out_fd < 0 || err_fd < 0) throw std::runtime_error("cannot create " + out_path + " / " + err_path);
  const pid_t pid = testspawn::spawn_child(argv_text, cwd, out_fd, err_fd);
  ::close(out_fd);
  ::close(err_fd);
  if (pid < 0) throw std::runtime_error("cannot start " + argv_text[0] + " in " + cwd);
  return pid;
}

int wait_child(int pid, double timeout_s, bool* timed_out) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  int status = 0;
  if (timed_out) *timed_out = false;
  while (true) {
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) break;
    if (r < 0) return -1000;
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      if (timed_out) *timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return -WTERMSIG(status);
  return -1000;
}

namespace {

//! Opens /summary of path and calls f(group id) if it and the attribute exist.
template <class F>
void with_summary_attribute(const std::string& path, const std::string& name, F&& f) {
  H5E_auto2_t func = nullptr;
  void* data = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &func, &data);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file >= 0) {
    if (H5Lexists(file, "summary", H5P_DEFAULT) > 0) {
      const hid_t group = H5Gopen2(file, "summary", H5P_DEFAULT);
      if (group >= 0 && H5Aexists(group, name.c_str()) > 0) {
        const hid_t attr = H5Aopen(group, name.c_str(), H5P_DEFAULT);
        if (attr >= 0) {
          f(attr);
          H5Aclose(attr);
        }
      }
      if (group >= 0) H5Gclose(group);
    }
    H5Fclose(file);
  }
  H5Eset_auto2(H5E_DEFAULT, func, data);
}

}  // namespace

double summary_attribute(const std::string& path, const std::string& name) {
  double value = std::numeric_limits<double>::quiet_NaN();
  with_summary_attribute(path, name, [&value](hid_t attr) {
    double v = 0;
    if (H5Aread(attr, H5T_NATIVE_DOUBLE, &v) >= 0) value = v;
  });
  return value;
}

std::string summary_string(const std::string& path, const std::string& name) {
  std::string value;
  with_summary_attribute(path, name, [&value](hid_t attr) {
    const hid_t type = H5Aget_type(attr);
    char* text = nullptr;
    if (H5Tis_variable_str(type) > 0 && H5Aread(attr, type, &text) >= 0 && text != nullptr) {
      value = text;
      H5free_memory(text);
    }
    H5Tclose(type);
  });
  return value;
}

bool granmix_has_openmp() {
  const std::string out = run_granmix({"info"}).out;
  const std::size_t line = out.find("backends:");
  return line != std::string::npos &&
         out.substr(line, out.find('\n', line) - line).find(" openmp") != std::string::npos;
}

}  // namespace granmix::apptest
