// `granmix study` end to end on a tiny study, resuming, and `granmix plot`.
#include "app_test_support.hpp"
#include "study_test_support.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace granmix {
namespace {

namespace fs = std::filesystem;
using apptest::read_text;
using apptest::run_granmix;
using apptest::scratch_dir;
using apptest::write_text;
using studytest::lines_of;
using studytest::read_csv;

//! The tiny study in dir/out; figures only where a test looks at them (Python costs seconds).
std::vector<std::string> study_args(const std::string& dir, bool figures = false) {
  std::vector<std::string> args{"study", dir + "/tiny.toml", "--jobs", "2", "--threads-per-job", "1",
                                "-o",    dir + "/out"};
  if (!figures) args.push_back("--no-figures");
  return args;
}

//! Whether out has a line "... <what> <run>" with the run name as a whole word.
bool line_with(const std::string& out, const std::string& what, const std::string& run) {
  for (const auto& line : lines_of(out)) {
    const auto at = line.find(what + " " + run);
    if (at == std::string::npos) continue;
    const std::size_t end = at + what.size() + 1 + run.size();
    if (end == line.size() || line[end] == ' ') return true;
  }
  return false;
}

TEST(StudyRun, TinyStudyEndToEndWritesTheCsvAndTheFigures) {
  const std::string dir = scratch_dir();
  write_text(dir + "/tiny.toml", studytest::kTinyStudy);
  const auto r = run_granmix(study_args(dir, true));
  ASSERT_EQ(r.rc, 0) << r.out << r.err;
  // A progress line per run start and finish; the duplicate ran once.
  for (const char* run : {"mu_0.2", "mu_0.5", "mu_1.0", "law_hertz_0.5"}) {
    EXPECT_TRUE(line_with(r.out, "start", run)) << run << "\n" << r.out;
    EXPECT_TRUE(line_with(r.out, "done", run)) << run << "\n" << r.out;
  }
  EXPECT_FALSE(line_with(r.out, "start", "law_hooke_0.5")) << r.out;
  EXPECT_TRUE(fs::exists(dir + "/out/bed.h5"));
  EXPECT_FALSE(fs::exists(dir + "/out/.partial/mu_0.2"));  // moved into runs/ on success

  const auto csv = read_csv(dir + "/out/summary.csv");
  ASSERT_EQ(csv.size(), 4u);
  EXPECT_EQ(csv.at("mu_0.5").at("aliases"), "law_hooke_0.5");
  EXPECT_EQ(csv.at("law_hertz_0.5").at("contact.normal"), "hertz");
  EXPECT_EQ(csv.at("mu_0.2").at("contact.normal"), "hooke");  // the base value, for every run
  EXPECT_EQ(csv.at("mu_1.0").at("material.friction"), "1.0");
  for (const auto& [name, row] : csv) {
    SCOPED_TRACE(name);
    EXPECT_EQ(row.at("exit_status"), "0");
    EXPECT_EQ(row.at("state"), "ran");
    // P_B in cm/s: the file's /summary P_B [m/s] times 100.
    const double p_b = apptest::summary_attribute(dir + "/out/runs/" + name + ".h5", "P_B");
    ASSERT_FALSE(row.at("P_B_cm_s").empty());
    EXPECT_NEAR(std::stod(row.at("P_B_cm_s")), 100 * p_b, 1e-6 * 100 * p_b);
    for (const char* col : {"P_B_x_cm_s", "P_B_y_cm_s", "P_B_z_cm_s", "Y_all_final", "Y_all_mean", "wall_seconds"})
      EXPECT_FALSE(row.at(col).empty()) << col;
    EXPECT_EQ(row.at("t2"), "0.04");  // the window [0, 100] clipped to the run
  }
  for (const char* f :
       {"pi_mu.png", "Y_mu.png", "fit_mu.png", "fit_mu_fit.csv", "table_law.csv", "table_law.md", "view.png"}) {
    const std::string path = dir + "/out/figures/" + f;
    EXPECT_TRUE(fs::exists(path) && fs::file_size(path) > 40) << path << "\n" << r.out << r.err;
  }
  const std::string table = read_text(dir + "/out/figures/table_law.md");
  EXPECT_NE(table.find("hertz"), std::string::npos) << table;
  EXPECT_NE(table.find("hooke"), std::string::npos) << table;
}

TEST(StudyRun, SecondInvocationSkipsFinishedRunsAndRedoesBrokenOnes) {
  const std::string dir = scratch_dir();
  write_text(dir + "/tiny.toml", studytest::kTinyStudy);
  auto first = run_granmix(study_args(dir));
  ASSERT_EQ(first.rc, 0) << first.out << first.err;
  const std::string first_p_b = read_csv(dir + "/out/summary.csv").at("mu_1.0").at("P_B_cm_s");
  const std::string runs = dir + "/out/runs/";
  std::map<std::string, fs::file_time_type> stamp;
  for (const char* run : {"mu_0.2", "mu_0.5", "mu_1.0", "law_hertz_0.5"})
    stamp[run] = fs::last_write_time(runs + run + ".h5");
  const auto bed_stamp = fs::last_write_time(dir + "/out/bed.h5");

  const auto second = run_granmix(study_args(dir));
  ASSERT_EQ(second.rc, 0) << second.out << second.err;
  EXPECT_NE(second.out.find("bed: reusing"), std::string::npos) << second.out;
  for (const auto& [run, t] : stamp) {
    EXPECT_TRUE(line_with(second.out, "skip", run)) << run << "\n" << second.out;
    EXPECT_FALSE(line_with(second.out, "start", run)) << run << "\n" << second.out;
    EXPECT_EQ(fs::last_write_time(runs + run + ".h5"), t) << run;
  }
  EXPECT_EQ(fs::last_write_time(dir + "/out/bed.h5"), bed_stamp);
  EXPECT_EQ(read_csv(dir + "/out/summary.csv").at("mu_0.2").at("state"), "skipped");

  // Truncated results (the copy that the tables are made from, and the output), an output
  // without its completion marker, and a marker of a run from another bed: all three are run
  // again, the fourth is not.
  const std::string results = dir + "/out/results/";
  fs::resize_file(results + "mu_1.0.h5", fs::file_size(results + "mu_1.0.h5") / 2);
  fs::resize_file(runs + "mu_1.0.h5", fs::file_size(runs + "mu_1.0.h5") / 2);
  fs::remove(runs + "mu_0.2.done");
  std::string marker = read_text(runs + "law_hertz_0.5.done");
  marker.replace(marker.find("bed=") + 4, 4, "0000");
  write_text(runs + "law_hertz_0.5.done", marker);
  const auto third = run_granmix(study_args(dir));
  ASSERT_EQ(third.rc, 0) << third.out << third.err;
  for (const char* run : {"mu_1.0", "mu_0.2", "law_hertz_0.5"}) {
    EXPECT_TRUE(line_with(third.out, "start", run)) << run << "\n" << third.out;
    EXPECT_TRUE(line_with(third.out, "done", run)) << run << "\n" << third.out;
  }
  EXPECT_TRUE(line_with(third.out, "skip", "mu_0.5")) << third.out;
  EXPECT_EQ(fs::last_write_time(runs + "mu_0.5.h5"), stamp["mu_0.5"]);
  const auto csv = read_csv(dir + "/out/summary.csv");
  EXPECT_EQ(csv.at("mu_1.0").at("state"), "ran");
  EXPECT_FALSE(csv.at("mu_1.0").at("P_B_cm_s").empty());
  // The rerun is the same computation from the same bed: the same P_B.
  EXPECT_EQ(csv.at("mu_1.0").at("P_B_cm_s"), first_p_b);
}

TEST(StudyRun, FailedRunIsReportedTheOthersFinishAndItIsTriedAgain) {
  const std::string dir = scratch_dir();
  // A run whose scene is valid but does not fit the bed: the floor raised under the settled
  // particles, so `granmix run --initial` refuses it (exit 2) in the child, not in the planner.
  write_text(dir + "/tiny.toml", std::string(studytest::kTinyStudy) + R"(
[[run]]
name = "broken"
set = { "domain.min" = [0.0, 0.02, 0.0], "stirrer.start" = [0.03, 0.02] }
)");
  const auto r = run_granmix(study_args(dir, true));
  EXPECT_EQ(r.rc, 1) << r.out << r.err;
  EXPECT_TRUE(line_with(r.out, "FAILED", "broken")) << r.out;
  EXPECT_TRUE(line_with(r.out, "done", "mu_0.5")) << r.out;
  EXPECT_FALSE(fs::exists(dir + "/out/runs/broken.h5"));
  EXPECT_FALSE(fs::exists(dir + "/out/runs/broken.done"));
  EXPECT_NE(read_text(dir + "/out/logs/broken.log").find("--initial"), std::string::npos);
  const auto csv = read_csv(dir + "/out/summary.csv");
  EXPECT_EQ(csv.at("broken").at("state"), "failed");
  EXPECT_EQ(csv.at("broken").at("exit_status"), "2");
  EXPECT_TRUE(csv.at("broken").at("P_B_cm_s").empty());
  EXPECT_EQ(csv.at("mu_0.5").at("state"), "ran");
  EXPECT_TRUE(fs::exists(dir + "/out/figures/pi_mu.png"));  // figures of the runs that finished

  const auto again = run_granmix(study_args(dir));
  EXPECT_EQ(again.rc, 1);
  EXPECT_TRUE(line_with(again.out, "start", "broken")) << again.out;
  EXPECT_TRUE(line_with(again.out, "skip", "mu_0.5")) << again.out;
}

TEST(StudyRun, RunWhoseSimulationFailedIsKeptUnlessRetried) {
  const std::string dir = scratch_dir();
  // The tiny study with a run "squeezed" whose guard trips at this overlap [reduced radii].
  const auto write_study = [&dir](const char* max_overlap) {
    write_text(dir + "/tiny.toml",
               std::string(studytest::kTinyStudy) +
                   "\n[[run]]\nname = \"squeezed\"\nset = { \"guard.max_overlap\" = " + max_overlap + " }\n");
  };
  // The guard stops this run at its first contact overlap beyond 1 % of the reduced radius:
  // the simulation fails (exit status 3), and would the same way every time.
  write_study("0.01");
  const auto first = run_granmix(study_args(dir));
  EXPECT_EQ(first.rc, 1) << first.out << first.err;
  EXPECT_TRUE(line_with(first.out, "FAILED", "squeezed")) << first.out;
  EXPECT_NE(first.out.find("exit status 3"), std::string::npos) << first.out;
  EXPECT_EQ(read_csv(dir + "/out/summary.csv").at("squeezed").at("exit_status"), "3");

  const auto again = run_granmix(study_args(dir));
  EXPECT_EQ(again.rc, 1) << again.out << again.err;
  EXPECT_TRUE(line_with(again.out, "keep", "squeezed")) << again.out;
  EXPECT_FALSE(line_with(again.out, "start", "squeezed")) << again.out;
  EXPECT_NE(again.out.find("--retry-failed"), std::string::npos) << again.out;
  const auto csv = read_csv(dir + "/out/summary.csv");
  EXPECT_EQ(csv.at("squeezed").at("state"), "failed");
  EXPECT_EQ(csv.at("squeezed").at("exit_status"), "3");
  // Nor does the Slurm submit step list it: its index is not among the runs to submit.
  const auto unfinished = run_granmix({"study", dir + "/tiny.toml", "-o", dir + "/out", "--print-unfinished"});
  ASSERT_EQ(unfinished.rc, 0) << unfinished.err;
  EXPECT_EQ(lines_of(unfinished.out).at(1), "") << unfinished.out;
  const auto asked =
      run_granmix({"study", dir + "/tiny.toml", "-o", dir + "/out", "--print-unfinished", "--retry-failed"});
  EXPECT_NE(lines_of(asked.out).at(1), "") << asked.out;

  std::vector<std::string> retry = study_args(dir);
  retry.push_back("--retry-failed");
  const auto retried = run_granmix(retry);
  EXPECT_EQ(retried.rc, 1) << retried.out << retried.err;
  // --retry-failed: run again (from its last checkpoint, here the one at t = 0), and failed
  // again. Then a changed run is another run: with a looser guard the same name starts afresh
  // (its fingerprint differs) and finishes.
  EXPECT_FALSE(line_with(retried.out, "keep", "squeezed")) << retried.out;
  EXPECT_TRUE(line_with(retried.out, "[1/1] resume", "squeezed") || line_with(retried.out, "[1/1] start", "squeezed"))
      << retried.out;
  EXPECT_TRUE(line_with(retried.out, "FAILED", "squeezed")) << retried.out;

  write_study("2.0");
  const auto changed = run_granmix(study_args(dir));
  EXPECT_EQ(changed.rc, 0) << changed.out << changed.err;
  EXPECT_FALSE(line_with(changed.out, "keep", "squeezed")) << changed.out;
  EXPECT_TRUE(line_with(changed.out, "done", "squeezed")) << changed.out;
}

TEST(Plot, PlotsFilesAndFailsClearlyWithoutPython) {
  const std::string dir = scratch_dir();
  std::vector<std::string> args{"run", "-q", "-o", dir + "/a.h5"};
  args.insert(args.end(), apptest::kSmallRun.begin(), apptest::kSmallRun.end());
  ASSERT_EQ(run_granmix(args).rc, 0);
  const auto r = run_granmix({"plot", dir + "/a.h5", "-o", dir + "/fig", "--times", "0", "0.04"});
  ASSERT_EQ(r.rc, 0) << r.out << r.err;
  for (const char* f : {"pi.png", "Y.png", "particles_a.png"}) EXPECT_TRUE(fs::exists(dir + "/fig/" + f)) << f;

  setenv("GRANMIX_PYTHON", (dir + "/no-python").c_str(), 1);
  const auto no_python = run_granmix({"plot", dir + "/a.h5", "-o", dir + "/fig2"});
  unsetenv("GRANMIX_PYTHON");
  EXPECT_EQ(no_python.rc, 1);
  EXPECT_NE(no_python.err.find("no Python interpreter"), std::string::npos) << no_python.err;

  // A Python without matplotlib: a script named python that fails the import probe.
  write_text(dir + "/python", "#!/bin/sh\nexit 1\n");
  fs::permissions(dir + "/python", fs::perms::owner_all);
  setenv("GRANMIX_PYTHON", (dir + "/python").c_str(), 1);
  const auto no_modules = run_granmix({"plot", dir + "/a.h5", "-o", dir + "/fig3"});
  unsetenv("GRANMIX_PYTHON");
  EXPECT_EQ(no_modules.rc, 1);
  EXPECT_NE(no_modules.err.find("matplotlib"), std::string::npos) << no_modules.err;

  setenv("GRANMIX_PLOT_SCRIPT", (dir + "/missing.py").c_str(), 1);
  const auto no_script = run_granmix({"plot", dir + "/a.h5", "-o", dir + "/fig4"});
  unsetenv("GRANMIX_PLOT_SCRIPT");
  EXPECT_EQ(no_script.rc, 1);
  EXPECT_NE(no_script.err.find("missing.py"), std::string::npos) << no_script.err;
}

}  // namespace
}  // namespace granmix
