// The analysis in a run: the /timeseries analysis columns (one value per row, equal to
// analyze_state of the state at that row), the end-of-run /summary (P_B from the rows), and
// `granmix analyze FILE` (table, /analysis + /summary, exit codes).
#include "app_test_support.hpp"

#include <analysis/mixing.hpp>
#include <analysis/state.hpp>
#include <driver/run_job.hpp>
#include <io/reader.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace granmix::apptest {
namespace {

std::vector<std::string> small_run(std::vector<std::string> extra) {
  std::vector<std::string> args{"run"};
  args.insert(args.end(), kSmallRun.begin(), kSmallRun.end());
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(AnalysisRun, ColumnsHaveOneValuePerRowAndMatchTheState) {
  const std::string dir = scratch_dir();
  const Result r = run_granmix(small_run({"-q", "-o", "run.h5"}), dir);
  ASSERT_EQ(r.rc, 0) << r.err;
  const std::string file = dir + "/run.h5";
  const auto t = read_timeseries(file, "t");
  ASSERT_EQ(t.size(), 6u);
  const std::vector<std::string> names = timeseries_columns(file);
  for (const std::string& c : analysis::state_columns()) {
    ASSERT_NE(std::find(names.begin(), names.end(), c), names.end()) << c;
    const auto values = read_timeseries(file, c);
    EXPECT_EQ(values.size(), t.size()) << c;
    for (double v : values) EXPECT_TRUE(std::isfinite(v)) << c;
  }
  const auto Pi = read_timeseries(file, "Pi"), Pi_x = read_timeseries(file, "Pi_x"),
             Pi_y = read_timeseries(file, "Pi_y"), Pi_z = read_timeseries(file, "Pi_z"),
             H = read_timeseries(file, "H_PB");
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_NEAR(Pi[i] * Pi[i], Pi_x[i] * Pi_x[i] + Pi_y[i] * Pi_y[i] + Pi_z[i] * Pi_z[i], 1e-12);
    EXPECT_GT(H[i], 0.0);
    EXPECT_LT(H[i], 0.4);  // below the box's top
  }
  // The row at a snapshot's time is analyze_state of that snapshot, bit for bit (SI units).
  const Scene scene = parse_scene(read_run_attributes(file).scene);
  for (std::size_t k : {std::size_t{0}, std::size_t{2}}) {
    const Snapshot s = read_snapshot(file, k);
    const std::size_t row = k * 2;  // a snapshot every 2 rows
    ASSERT_EQ(t[row], s.t);
    const auto expected =
        analysis::to_row(analysis::analyze_state(s.x, s.v, s.r, analysis::analysis_params(scene, s.r)));
    for (std::size_t c = 0; c < analysis::state_columns().size(); ++c) {
      const std::string& name = analysis::state_columns()[c];
      EXPECT_TRUE(same_bits(read_timeseries(file, name)[row], expected[c])) << name << " at row " << row;
    }
  }
}

TEST(AnalysisRun, SummaryHoldsPBOverTheWindowClippedToTheRun) {
  const std::string dir = scratch_dir();
  // The paper's window [0, 100] s reaches past the 0.05 s run: clipped to [0, 0.05].
  const Result r = run_granmix(small_run({"-q", "-o", "run.h5"}), dir);
  ASSERT_EQ(r.rc, 0) << r.err;
  const std::string file = dir + "/run.h5";
  const auto t = read_timeseries(file, "t");
  const analysis::TimeAverage p = analysis::time_averaged(
      t, read_timeseries(file, "Pi_x"), read_timeseries(file, "Pi_y"), read_timeseries(file, "Pi_z"), 0.0, 0.05);
  EXPECT_TRUE(same_bits(summary_attribute(file, "P_B"), p.P_B));
  EXPECT_TRUE(same_bits(summary_attribute(file, "P_B_x"), p.P_B_x));
  EXPECT_TRUE(same_bits(summary_attribute(file, "P_B_y"), p.P_B_y));
  EXPECT_TRUE(same_bits(summary_attribute(file, "P_B_z"), p.P_B_z));
  EXPECT_EQ(summary_attribute(file, "t1"), 0.0);
  EXPECT_EQ(summary_attribute(file, "t2"), t.back());
  EXPECT_EQ(summary_attribute(file, "samples"), 6.0);
  EXPECT_EQ(summary_string(file, "source"), "timeseries");
  EXPECT_GT(p.P_B, 0.0);
  EXPECT_NE(r.out.find("P_B = "), std::string::npos) << r.out;

  // A window inside the run (rows at 0.01, 0.02, 0.03 in it).
  const Result w = run_granmix(small_run({"-q", "--set", "analysis.window=[0.005,0.035]", "-o", "w.h5"}), dir);
  ASSERT_EQ(w.rc, 0) << w.err;
  EXPECT_EQ(summary_attribute(dir + "/w.h5", "t1"), 0.005);
  EXPECT_EQ(summary_attribute(dir + "/w.h5", "t2"), 0.035);
  EXPECT_EQ(summary_attribute(dir + "/w.h5", "samples"), 3.0);
}

TEST(AnalysisRun, AnalyzePrintsPBOfAFinishedRun) {
  const std::string dir = scratch_dir();
  ASSERT_EQ(run_granmix(small_run({"-q", "-o", "run.h5"}), dir).rc, 0);
  const Result r = run_granmix({"analyze", "run.h5"}, dir);
  ASSERT_EQ(r.rc, 0) << r.err;
  const std::size_t at = r.out.find("P_B = ");
  ASSERT_NE(at, std::string::npos) << r.out;
  std::size_t used = 0;
  const double printed = std::stod(r.out.substr(at + 6), &used);
  EXPECT_EQ(r.out.substr(at + 6 + used, 5), " cm/s") << r.out;
  const std::string file = dir + "/run.h5";
  const double p_b = summary_attribute(file, "P_B");  // m/s: the run's own, from its rows
  EXPECT_EQ(summary_string(file, "source"), "timeseries") << "analyze keeps the run's P_B";
  EXPECT_NEAR(printed, 100 * p_b, 1e-4) << r.out;
  EXPECT_GT(p_b, 0.0);
  EXPECT_EQ(summary_attribute(file, "samples_snapshots"), 4.0);  // snapshots at 0, 0.02, 0.04, 0.05
  EXPECT_NE(r.out.find("4 snapshots"), std::string::npos) << r.out;

  const Result w = run_granmix({"analyze", "run.h5", "--window", "0", "0.04", "--rv", "0.02"}, dir);
  ASSERT_EQ(w.rc, 0) << w.err;
  EXPECT_NE(w.out.find("[0, 0.04] s used (3 snapshots)"), std::string::npos) << w.out;
  EXPECT_NE(w.out.find("R_V = 0.02 m"), std::string::npos) << w.out;
  EXPECT_EQ(summary_attribute(file, "rv_snapshots"), 0.02);
}

TEST(AnalysisRun, AnalyzeOfBadInputIsExit2) {
  const std::string dir = scratch_dir();
  ASSERT_EQ(run_granmix(small_run({"-q", "-o", "run.h5"}), dir).rc, 0);
  std::filesystem::copy_file(dir + "/run.h5", dir + "/truncated.h5");
  std::filesystem::resize_file(dir + "/truncated.h5", std::filesystem::file_size(dir + "/run.h5") / 2);
  write_text(dir + "/text.h5", "not hdf5\n");
  write_text(dir + "/empty.h5", "");
  std::filesystem::create_directories(dir + "/folder.h5");
  for (const std::string name : {"missing.h5", "text.h5", "empty.h5", "truncated.h5", "folder.h5",
                                 "run.checkpoint.h5"}) {  // a checkpoint is no output file
    const Result r = run_granmix({"analyze", name}, dir);
    EXPECT_EQ(r.rc, 2) << name << ": " << r.err;
    EXPECT_NE(r.err.find(name), std::string::npos) << r.err;
  }
  for (const auto& extra : std::vector<std::vector<std::string>>{{"--window", "1", "0"},
                                                                 {"--window", "-1", "1"},
                                                                 {"--window", "10", "20"},  // no snapshot in it
                                                                 {"--window", "0"},
                                                                 {"--window", "0", "nan"},
                                                                 {"--rv", "0"},
                                                                 {"--rv", "-1"},
                                                                 {"--rv", "inf"},
                                                                 {"--rv", "abc"}}) {
    std::vector<std::string> args{"analyze", "run.h5"};
    args.insert(args.end(), extra.begin(), extra.end());
    const Result r = run_granmix(args, dir);
    EXPECT_EQ(r.rc, 2) << extra.front() << " " << extra.back() << ": " << r.err;
    EXPECT_FALSE(r.err.empty());
  }
  EXPECT_EQ(run_granmix({"analyze"}, dir).rc, 2);
  // The good file is still fine after all that.
  EXPECT_EQ(run_granmix({"analyze", "run.h5"}, dir).rc, 0);
}

}  // namespace
}  // namespace granmix::apptest
