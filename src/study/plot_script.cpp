// Locating and running the plot script (see plot_script.hpp).
#include "study/plot_script.hpp"

#include "study/process_pool.hpp"

#include <scene/number_text.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

namespace granmix::study {

namespace {

std::string self_executable() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : p.string();
}

bool is_file(const std::string& p) {
  std::error_code ec;
  return !p.empty() && std::filesystem::is_regular_file(p, ec);
}

//! Runs argv with stdout/stderr inherited; the exit status.
int run_inherited(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  std::cout.flush();
  std::cerr.flush();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  if (pid < 0) throw PlotError("cannot start " + argv[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

}  // namespace

std::string find_plot_script() {
  std::vector<std::string> tried;
  if (const char* env = std::getenv("GRANMIX_PLOT_SCRIPT")) {
    if (is_file(env)) return env;
    throw PlotError(std::string("GRANMIX_PLOT_SCRIPT=") + env + ": no such file");
  }
  const std::string exe = self_executable();
  if (!exe.empty())
    tried.push_back((std::filesystem::path(exe).parent_path() / ".." / "share" / "granmix" / "plot.py")
                        .lexically_normal()
                        .string());
#ifdef GRANMIX_INSTALL_SCRIPTS_DIR
  tried.push_back(std::string(GRANMIX_INSTALL_SCRIPTS_DIR) + "/plot.py");
#endif
#ifdef GRANMIX_SOURCE_SCRIPTS_DIR
  tried.push_back(std::string(GRANMIX_SOURCE_SCRIPTS_DIR) + "/plot.py");
#endif
  for (const auto& p : tried)
    if (is_file(p)) return p;
  std::string list;
  for (const auto& p : tried) list += "\n  " + p;
  throw PlotError("cannot find the plot script plot.py (set GRANMIX_PLOT_SCRIPT); looked at:" + list);
}

std::string find_python() {
  const char* env = std::getenv("GRANMIX_PYTHON");
  const std::string python = env ? env : "/usr/bin/python3";
  if (::access(python.c_str(), X_OK) != 0)
    throw PlotError("no Python interpreter at " + python + " (install python3, or set GRANMIX_PYTHON)");
  // Quietly: only whether the modules import matters here.
  Command probe{"python", {python, "-c", "import h5py, numpy, matplotlib"}, "/dev/null"};
  if (run_one(probe).exit_status != 0)
    throw PlotError(python +
                    " cannot import h5py, numpy and matplotlib (Debian: apt-get install python3-h5py "
                    "python3-numpy python3-matplotlib; or set GRANMIX_PYTHON)");
  return python;
}

int run_plot_script(const std::vector<std::string>& args) {
  const std::string script = find_plot_script();
  std::vector<std::string> argv{find_python(), script};
  argv.insert(argv.end(), args.begin(), args.end());
  return run_inherited(argv);
}

int plot_files(const std::vector<std::string>& files, const std::string& out_dir, const std::vector<double>& times) {
  std::vector<std::string> args(files);
  args.insert(args.end(), {"-o", out_dir});
  if (!times.empty()) {
    args.push_back("--times");
    for (double t : times) args.push_back(scene_detail::format_double(t));
  }
  return run_plot_script(args);
}

}  // namespace granmix::study
