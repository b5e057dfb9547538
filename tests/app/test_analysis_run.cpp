// The analysis in a run: the /timeseries analysis columns (one value per row, equal to
// analyze_state of the state at that row), the end-of-run /summary (P_B from the rows), and
// `granmix analyze FILE` (table, /analysis + /summary, the mixing indices' options, exit codes).
#include "app_test_support.hpp"

#include <analysis/mixing.hpp>
#include <analysis/state.hpp>
#include <driver/run_job.hpp>
#include <io/h5_util.hpp>
#include <io/reader.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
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

//! /analysis/<name> of an output file (what granmix analyze wrote).
std::vector<double> read_analysis(const std::string& path, const std::string& name) {
  h5::Handle file = h5::open_file(path, H5F_ACC_RDONLY);
  h5::Handle dset = h5::open_dataset(file.get(), "analysis/" + name, path);
  std::vector<double> values(h5::dataset_dims(dset.get(), path, name).at(0));
  if (!values.empty()) H5Dread(dset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  return values;
}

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
  // The row at a snapshot's time is analyze_state of that snapshot, bit for bit (SI units),
  // Doucet_position against the t = 0 snapshot (the settled bed the run keeps).
  const Scene scene = parse_scene(read_run_attributes(file).scene);
  const Snapshot t0 = read_snapshot(file, 0);
  ASSERT_EQ(t0.t, 0.0);
  const analysis::PositionReference reference = analysis::make_position_reference(t0.x, t0.id);
  for (std::size_t k : {std::size_t{0}, std::size_t{2}}) {
    const Snapshot s = read_snapshot(file, k);
    const std::size_t row = k * 2;  // a snapshot every 2 rows
    ASSERT_EQ(t[row], s.t);
    const auto expected = analysis::to_row(
        analysis::analyze_state(s.x, s.v, s.r, s.id, analysis::analysis_params(scene, s.r), &reference));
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

// The mixing indices of granmix analyze: the run's own keys by default (its /timeseries row at
// a snapshot's time, bit for bit), each option in place of its key, an option computing an
// index the run had off, and bad values exit 2 naming the option, the key and its range.
TEST(AnalysisRun, AnalyzeTakesTheMixingIndicesKeys) {
  const std::string dir = scratch_dir();
  ASSERT_EQ(run_granmix(small_run({"-q", "-o", "run.h5", "--set", "analysis.lacey=false"}), dir).rc, 0);
  const std::string file = dir + "/run.h5";
  for (const double v : read_timeseries(file, "Lacey")) EXPECT_TRUE(std::isnan(v));
  Result r = run_granmix({"analyze", "run.h5"}, dir);
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("Lacey off"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("against snapshot 000000 at t = 0"), std::string::npos) << r.out;
  const auto nnm = read_analysis(file, "NNM"), doucet = read_analysis(file, "Doucet_position");
  const auto rows_nnm = read_timeseries(file, "NNM"), rows_doucet = read_timeseries(file, "Doucet_position");
  ASSERT_EQ(nnm.size(), 4u);
  for (std::size_t k : {std::size_t{0}, std::size_t{1}}) {  // snapshots at 0 and 0.02 s: rows 0 and 2
    EXPECT_TRUE(same_bits(nnm[k], rows_nnm[2 * k])) << k;
    EXPECT_TRUE(same_bits(doucet[k], rows_doucet[2 * k])) << k;
  }
  for (const double v : read_analysis(file, "Lacey")) EXPECT_TRUE(std::isnan(v));

  // An option of the index alone computes it where the run had it off.
  r = run_granmix({"analyze", "run.h5", "--lacey-cell", "3"}, dir);
  ASSERT_EQ(r.rc, 0) << r.err;
  for (const double v : read_analysis(file, "Lacey")) EXPECT_FALSE(std::isnan(v));

  r = run_granmix({"analyze", "run.h5", "--lacey-cell", "3", "--lacey-fraction", "count", "--lacey-min-count", "2",
                   "--neighbours", "4", "--mixing-classes", "y_classes"},
                  dir);
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("classes y_classes; Lacey cells of 3 largest diameters, by count, at least 2 particles; "
                       "NNM 4 neighbours"),
            std::string::npos)
      << r.out;
  for (const double v : read_analysis(file, "Lacey")) EXPECT_FALSE(std::isnan(v));
  EXPECT_FALSE(same_bits(read_analysis(file, "NNM")[1], nnm[1]));

  for (const auto& [option, value, range] : std::vector<std::array<std::string, 3>>{
           {"--lacey-cell", "0.2", "[0.5, 100.0]"},
           {"--lacey-fraction", "mass", "volume, count"},
           {"--lacey-min-count", "0", "[1, 1000000]"},
           {"--neighbours", "101", "[1, 100]"},
           {"--mixing-classes", "mean", "median, y_classes"},
           {"--lacey-cell", "abc", "expected a number"},
           {"--lacey-min-count", "2 analysis.lacey=false", "expected an integer"}}) {
    const Result bad = run_granmix({"analyze", "run.h5", option, value}, dir);
    EXPECT_EQ(bad.rc, 2) << option << ": " << bad.err;
    EXPECT_NE(bad.err.find(option), std::string::npos) << bad.err;
    std::string key = "analysis." + option.substr(2);
    std::replace(key.begin(), key.end(), '-', '_');
    EXPECT_NE(bad.err.find(key), std::string::npos) << bad.err;
    EXPECT_NE(bad.err.find(range), std::string::npos) << bad.err;
  }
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
