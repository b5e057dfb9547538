// `granmix analyze` keeps the run's own P_B (from its /timeseries rows) and writes the one it
// recomputes from the snapshots beside it; --exclude-stroke-ends adds P_B without the stroke
// ends, and a bad value is refused naming the option and its range before anything is written.
#include <driver/run_analysis.hpp>
#include <driver/run_results.hpp>

#include "analysis/stroke_ends.hpp"
#include "scene/input_error.hpp"
#include "scene/scene.hpp"

#include <io/h5_util.hpp>
#include <io/output_file.hpp>
#include <io/summary.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace granmix;

//! 8 particles at t, moving apart along x.
Snapshot particles_moving_apart(double t) {
  Snapshot s;
  s.t = t;
  for (int p = 0; p < 8; ++p) {
    const double x = 0.05 + 0.02 * (p % 2), y = 0.02 + 0.02 * ((p / 2) % 2), z = 0.05 + 0.02 * (p / 4);
    s.x.insert(s.x.end(), {x, y, z});
    s.v.insert(s.v.end(), {(x - 0.06) * (1 + t), 0.0, 0.0});
    s.w.insert(s.w.end(), {0, 0, 0});
    s.r.push_back(0.01);
    s.id.push_back(p);
  }
  return s;
}

//! A new output file of the paper's scene with one override (its analysis window), dt = 1e-5 s.
OutputFile new_paper_output(const std::string& path, const std::string& window,
                            const std::vector<std::string>& columns) {
  std::remove(path.c_str());
  RunAttributes attributes;
  attributes.scene = to_toml(default_scene({window}));
  attributes.version = "test";
  attributes.backend = "serial";
  attributes.dt = 1e-5;
  OutputOptions options;
  options.write_xdmf = false;
  return OutputFile::create(path, attributes, columns, options);
}

//! A paper-scene file (window [0, 20] s) with rows every 0.5 s: Pi_x = 1, spiking to 10 at the
//! rows 9.5, 10, 10.5 around the stroke end at 10 s, and 3 snapshots (t = 0, 10, 20) of 8
//! particles moving apart; the run's /summary as a run writes it.
std::string write_run_file(const std::string& name) {
  const std::string path = std::string(GRANMIX_ANALYSIS_SCRATCH) + "/" + name;
  OutputFile out = new_paper_output(path, "analysis.window=[0.0, 20.0]", {"t", "Pi_x", "Pi_y", "Pi_z"});
  for (int i = 0; i <= 40; ++i) {
    const double t = 0.5 * i;
    out.append_row({t, t >= 9.5 && t <= 10.5 ? 10.0 : 1.0, 0.5, 0.0});
    if (i % 20 == 0) out.write_snapshot(particles_moving_apart(t));
  }
  out.close();
  EXPECT_TRUE(write_timeseries_summary(path, default_scene({"analysis.window=[0.0, 20.0]"})).has_value());
  return path;
}

double attribute(const std::string& path, const std::string& name) {
  h5::QuietErrors quiet;
  h5::Handle file = h5::open_file(path, H5F_ACC_RDONLY);
  h5::Handle g = h5::open_group(file.get(), "summary", path);
  if (!h5::attribute_exists(g.get(), name)) return std::numeric_limits<double>::quiet_NaN();
  return h5::read_double_attribute(g.get(), name, path, "/summary");
}

bool has_attribute(const std::string& path, const std::string& name) { return !std::isnan(attribute(path, name)); }

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(AnalyzeJob, KeepsTheRunsPBAndWritesTheSnapshotsOneBesideIt) {
  const std::string path = write_run_file("keep.h5");
  const double run_p_b = attribute(path, "P_B"), run_x = attribute(path, "P_B_x"), run_t2 = attribute(path, "t2");
  std::ostringstream out;
  AnalyzeOptions o;
  o.file = path;
  o.window = std::array<double, 2>{0, 10};
  ASSERT_EQ(analyze_job(o, out), 0);
  EXPECT_TRUE(same_bits(attribute(path, "P_B"), run_p_b));
  EXPECT_TRUE(same_bits(attribute(path, "P_B_x"), run_x));
  EXPECT_EQ(attribute(path, "t2"), run_t2);
  EXPECT_EQ(run_t2, 20.0);
  const analysis::AnalysisResult r = analysis::analyze_file(path, std::array<double, 2>{0, 10});
  EXPECT_TRUE(same_bits(attribute(path, "P_B_snapshots"), r.summary.P_B));
  EXPECT_EQ(attribute(path, "t2_snapshots"), 10.0);
  EXPECT_EQ(attribute(path, "samples_snapshots"), 2.0);
  EXPECT_NE(r.summary.P_B, run_p_b);  // two different numbers, both kept
  // No stroke ends asked for, none in the scene: none written.
  EXPECT_FALSE(has_attribute(path, "P_B_without_stroke_ends"));
  EXPECT_NE(out.str().find("the run's, from /timeseries over [0, 20] s"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("P_B from the snapshots = "), std::string::npos) << out.str();
}

TEST(AnalyzeJob, ExcludeStrokeEndsWritesBothPB) {
  const std::string path = write_run_file("strokes.h5");
  const double run_p_b = attribute(path, "P_B");
  std::ostringstream out;
  AnalyzeOptions o;
  o.file = path;
  o.exclude_stroke_ends = 1.0;
  ASSERT_EQ(analyze_job(o, out), 0);
  // Kept [0, 9] and [11, 19]: Pi_x = 1, Pi_y = 0.5 there.
  EXPECT_EQ(attribute(path, "P_B_x_without_stroke_ends"), 1.0);
  EXPECT_EQ(attribute(path, "P_B_y_without_stroke_ends"), 0.5);
  EXPECT_EQ(attribute(path, "P_B_without_stroke_ends"), std::sqrt(1.25));
  EXPECT_TRUE(same_bits(attribute(path, "P_B_with_stroke_ends"), run_p_b));
  EXPECT_TRUE(same_bits(attribute(path, "P_B"), run_p_b));
  EXPECT_EQ(attribute(path, "exclude_stroke_ends"), 1.0);
  EXPECT_EQ(attribute(path, "kept_time_without_stroke_ends"), 17.0);
  EXPECT_EQ(attribute(path, "stroke_ends"), 2.0);
  EXPECT_GT(run_p_b, std::sqrt(1.25));
  EXPECT_NE(out.str().find("P_B without the stroke ends = 111.8034 cm/s"), std::string::npos) << out.str();
}

TEST(AnalyzeJob, TheRunWritesPBWithoutStrokeEndsWhenTheSceneAsks) {
  const std::string path = write_run_file("scene_key.h5");
  ASSERT_TRUE(
      write_timeseries_summary(path, default_scene({"analysis.window=[0.0, 20.0]", "analysis.exclude_stroke_ends=1.0"}))
          .has_value());
  EXPECT_EQ(attribute(path, "P_B_without_stroke_ends"), std::sqrt(1.25));
}

//! The rows of a 30 s run with rows every 0.5 s: Pi_x = 1 + t / 10 (it grows stroke by stroke),
//! Pi_y = 0.5, Pi_z = 0, Pi = |(Pi_x, Pi_y, Pi_z)|, and the bar of the paper's schedule (period
//! 20 s: strokes [0, 10], [10, 20]; [20, 30] is the third, complete too) standing still in every
//! other step of the second stroke (bar_stalled_steps = half the row's steps there).
std::string write_stroke_file(const std::string& name) {
  const std::string path = std::string(GRANMIX_ANALYSIS_SCRATCH) + "/" + name;
  OutputFile out = new_paper_output(path, "analysis.window=[0.0, 30.0]",
                                    {"t", "Pi_x", "Pi_y", "Pi_z", "Pi", "bar_position", "bar_stalled_steps"});
  for (int i = 0; i <= 60; ++i) {
    const double t = 0.5 * i, px = 1 + t / 10;
    const double stalled = t > 10 && t <= 20 ? 25000 : 0;  // 0.5 s is 50000 steps
    const double bar = t <= 10 ? 0.03 + 0.01 * t : (t <= 20 ? 0.13 - 0.005 * (t - 10) : 0.08 + 0.01 * (t - 20));
    out.append_row({t, px, 0.5, 0.0, std::sqrt(px * px + 0.25), bar, stalled});
    if (i % 20 == 0) out.write_snapshot(particles_moving_apart(t));
  }
  out.close();
  EXPECT_TRUE(write_timeseries_summary(path, default_scene({"analysis.window=[0.0, 30.0]"})).has_value());
  return path;
}

TEST(AnalyzeJob, TheRunWritesPBPerStrokeAndItsErrorFromTheStrokes) {
  const std::string path = write_stroke_file("per_stroke.h5");
  // By hand: the trapezoid rule over each stroke's rows of Pi_x^2 + Pi_y^2.
  std::vector<double> blocks;
  for (int k = 0; k < 3; ++k) {
    double integral = 0;
    for (int i = 20 * k; i < 20 * (k + 1); ++i) {
      const double a = 1 + 0.05 * i, b = 1 + 0.05 * (i + 1);
      integral += 0.5 * 0.5 * (a * a + 0.25 + b * b + 0.25);
    }
    blocks.push_back(std::sqrt(integral / 10));
  }
  const auto per_stroke = read_summary_array(path, "P_B_per_stroke");
  ASSERT_TRUE(per_stroke);
  ASSERT_EQ(per_stroke->size(), 3u);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR((*per_stroke)[static_cast<std::size_t>(k)], blocks[static_cast<std::size_t>(k)], 1e-13);
  // The standard error of the root mean square of the blocks: sd(b^2) / (2 sqrt(n) P_B).
  double mean_square = 0;
  for (double b : blocks) mean_square += b * b / 3;
  double variance = 0;
  for (double b : blocks) variance += (b * b - mean_square) * (b * b - mean_square) / 2;
  EXPECT_NEAR(attribute(path, "P_B_strokes"), std::sqrt(mean_square), 1e-13);
  EXPECT_NEAR(attribute(path, "P_B_stroke_sem"), std::sqrt(variance / 3) / (2 * std::sqrt(mean_square)), 1e-13);
  // Three equal strokes that cover the window: their P_B is the run's.
  EXPECT_NEAR(attribute(path, "P_B_strokes"), attribute(path, "P_B"), 1e-13);
  EXPECT_EQ(attribute(path, "strokes"), 3.0);
  // The bar: stood half the steps of stroke 1, got 0.05 m back there, 0.1 m in the others.
  const auto stalled = read_summary_array(path, "bar_stalled_per_stroke");
  const auto travel = read_summary_array(path, "bar_travel_per_stroke");
  ASSERT_TRUE(stalled && travel);
  EXPECT_EQ(*stalled, (std::vector<double>{0.0, 0.5, 0.0}));
  EXPECT_NEAR((*travel)[0], 0.1, 1e-12);
  EXPECT_NEAR((*travel)[1], 0.05, 1e-12);
  EXPECT_NEAR((*travel)[2], 0.1, 1e-12);
  // The plain time mean of Pi over the window, and granmix analyze prints the strokes.
  EXPECT_GT(attribute(path, "Pi_mean"), 1.0);
  std::ostringstream out;
  AnalyzeOptions o;
  o.file = path;
  ASSERT_EQ(analyze_job(o, out), 0);
  char expected[64];
  std::snprintf(expected, sizeof expected, "%11.4f", 100 * blocks[2]);
  EXPECT_NE(out.str().find("P_B per stroke (3 complete strokes"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find(expected), std::string::npos) << out.str();
}

// The run writes every result of its list (run_result_fields: what summary.csv reads by name),
// NaN where its rows cannot give one: a name written by hand differently fails here.
TEST(AnalyzeJob, TheRunWritesEveryResultOfItsList) {
  const std::string path = write_stroke_file("every_result.h5");
  h5::QuietErrors quiet;
  h5::Handle file = h5::open_file(path, H5F_ACC_RDONLY);
  h5::Handle g = h5::open_group(file.get(), "summary", path);
  for (const RunResultField& f : run_result_fields()) {
    if (std::string(f.name) != "P_B_without_stroke_ends") {  // only with analysis.exclude_stroke_ends > 0
      EXPECT_TRUE(h5::attribute_exists(g.get(), f.name)) << f.name;
    }
  }
}

TEST(AnalyzeJob, BadExcludeStrokeEndsIsRefusedBeforeAnythingIsWritten) {
  const std::string path = write_run_file("bad.h5");
  const double run_p_b = attribute(path, "P_B");
  for (double h : {5.0, 7.5, -0.5, std::numeric_limits<double>::quiet_NaN()}) {
    std::ostringstream out;
    AnalyzeOptions o;
    o.file = path;
    o.exclude_stroke_ends = h;
    try {
      analyze_job(o, out);
      ADD_FAILURE() << h << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), "--exclude-stroke-ends") << e.what();
      EXPECT_NE(std::string(e.what()).find("must be in [0, stirrer.period / 4) = [0, 5.0) s"), std::string::npos)
          << e.what();
    }
  }
  EXPECT_TRUE(same_bits(attribute(path, "P_B"), run_p_b));
  EXPECT_FALSE(has_attribute(path, "P_B_snapshots"));
  EXPECT_FALSE(has_attribute(path, "P_B_without_stroke_ends"));
}

}  // namespace
