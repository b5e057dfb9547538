#pragma once
//! Running apps/scripts/plot.py (`granmix plot`, and the figures of `granmix study`).
//!
//! The script is looked for, in order: $GRANMIX_PLOT_SCRIPT; <dir of the granmix binary>/
//! ../share/granmix/plot.py (an installed, possibly relocated, tree); the install prefix's
//! share/granmix/plot.py; the source tree's apps/scripts/plot.py (compile-time paths). The
//! interpreter is $GRANMIX_PYTHON, else /usr/bin/python3 (Debian's, which has h5py, numpy and
//! matplotlib). Before the script runs, the interpreter is asked to import those modules, so
//! a missing one is reported as such (PlotError, exit code 1 in the CLI) instead of as a
//! Python traceback.
#include <stdexcept>
#include <string>
#include <vector>

namespace granmix::study {

struct PlotError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

//! The plot script's path; PlotError naming the places tried when there is none.
std::string find_plot_script();
//! The Python interpreter's path; PlotError when it is not there or lacks h5py/numpy/matplotlib.
std::string find_python();

//! Runs the plot script with args (stdout/stderr go to ours); returns its exit status.
//! Throws PlotError when the script or a usable Python is missing.
int run_plot_script(const std::vector<std::string>& args);

//! `granmix plot`: files -> PNGs in out_dir (plot.py FILE... -o DIR [--times ...]).
int plot_files(const std::vector<std::string>& files, const std::string& out_dir, const std::vector<double>& times);

}  // namespace granmix::study
