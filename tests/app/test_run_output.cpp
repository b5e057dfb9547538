// The output file of `granmix run`: layout, attributes, time series, snapshots; the impact
// scene; --settle-only; --initial.
#include "app_test_support.hpp"

#include <driver/backend.hpp>
#include <driver/run_job.hpp>
#include <driver/run_results.hpp>
#include <driver/timeseries_row.hpp>
#include <io/reader.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>

namespace granmix::apptest {
namespace {

std::vector<std::string> overrides_of(const std::vector<std::string>& args) {
  std::vector<std::string> o;
  for (std::size_t i = 0; i + 1 < args.size(); ++i)
    if (args[i] == "--set") o.push_back(args[i + 1]);
  return o;
}

template <class T>
bool bitwise_equal(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

TEST(RunOutput, ShortRunWritesTheLayout) {
  const std::string dir = scratch_dir();
  std::vector<std::string> args{"run"};
  args.insert(args.end(), kSmallRun.begin(), kSmallRun.end());
  args.insert(args.end(), {"-o", "run.h5"});
  const Result r = run_granmix(args, dir);
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("particle-steps/s"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("run.xdmf"), std::string::npos) << r.out;
  const std::string file = dir + "/run.h5";

  // Root attributes; the scene round-trips into the scene that ran.
  const RunAttributes a = read_run_attributes(file);
  RunOptions options;
  options.overrides = overrides_of(args);
  options.output_file = "run.h5";
  const Scene expected = resolve_scene(options);
  EXPECT_TRUE(parse_scene(a.scene) == expected) << a.scene;
  EXPECT_EQ(a.version, granmix_version());
  EXPECT_EQ(a.backend, to_string(default_backend()));
  EXPECT_EQ(a.threads, 1);
  EXPECT_EQ(a.dt, 1e-5);  // the paper's dt, as given

  // /timeseries: the eight run columns and the eighteen analysis columns (the paper's eight, the
  // mixing indices ten), equal lengths, a row per 0.01 s from t = 0 to 0.05 s.
  const std::vector<std::string> columns{"t",
                                         "kinetic_energy",
                                         "rotational_energy",
                                         "max_overlap_ratio",
                                         "bar_x",
                                         "bar_position",
                                         "bar_force_x",
                                         "bar_stalled_steps",
                                         "Pi",
                                         "Pi_x",
                                         "Pi_y",
                                         "Pi_z",
                                         "Y_small",
                                         "Y_large",
                                         "Y_all",
                                         "H_PB",
                                         "Lacey",
                                         "NNM",
                                         "Doucet_radius",
                                         "Doucet_radius_dx",
                                         "Doucet_radius_dy",
                                         "Doucet_radius_dz",
                                         "Doucet_position",
                                         "Doucet_position_dx",
                                         "Doucet_position_dy",
                                         "Doucet_position_dz"};
  EXPECT_EQ(timeseries_columns(file), columns);
  const auto t = read_timeseries(file, "t");
  ASSERT_EQ(t.size(), 6u);
  EXPECT_EQ(t.front(), 0.0);
  EXPECT_NEAR(t.back(), 0.05, 1e-12);
  for (std::size_t i = 1; i < t.size(); ++i) EXPECT_GT(t[i], t[i - 1]);
  for (const auto& c : columns) EXPECT_EQ(read_timeseries(file, c).size(), t.size()) << c;
  const auto ke = read_timeseries(file, "kinetic_energy"), overlap = read_timeseries(file, "max_overlap_ratio");
  const auto bar_x = read_timeseries(file, "bar_x"), bar_position = read_timeseries(file, "bar_position");
  const auto bar_force = read_timeseries(file, "bar_force_x"), stalled = read_timeseries(file, "bar_stalled_steps");
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_TRUE(std::isfinite(ke[i]) && ke[i] >= 0);
    EXPECT_TRUE(overlap[i] >= 0 && overlap[i] < 0.2) << overlap[i];
    // The bar's left face leaves 0.03 m at t = 0 at stroke / half period = 0.01 m/s.
    EXPECT_NEAR(bar_x[i], 0.03 + 0.01 * t[i], 1e-12);
    // A bar that has not stalled stands where the schedule puts it (bitwise: the shift is 0).
    EXPECT_EQ(stalled[i], 0.0) << "the 200-particle bed does not hold the bar back";
    EXPECT_EQ(bar_position[i], bar_x[i]);
    // The bed leans on the bar's +x face: the particles push it back (along -x), by less than
    // the bed's weight (200 particles of at most 3.3e-3 kg in 10 m/s^2).
    EXPECT_TRUE(bar_force[i] <= 0 && bar_force[i] > -7) << bar_force[i];
  }
  EXPECT_LT(bar_force.back(), 0.0) << "the bar touches the bed";

  // Snapshots every 0.02 s (2000 steps) from t = 0, and a last one at the end (0.05 s).
  ASSERT_EQ(count_snapshots(file), 4u);
  const double times[] = {0.0, 0.02, 0.04, 0.05};
  for (std::size_t k = 0; k < 4; ++k) {
    const Snapshot s = read_snapshot(file, k);
    EXPECT_NEAR(s.t, times[k], 1e-12);
    ASSERT_EQ(s.size(), 200u);
    for (std::size_t i = 0; i < s.size(); ++i) EXPECT_EQ(s.id[i], static_cast<std::int64_t>(i));
  }
  EXPECT_EQ(read_snapshot(file, 0).t, 0.0);
}

// The README's layout paragraph names every /timeseries column of the column lists
// (driver/timeseries_row.hpp, analysis/state.hpp), so a column added to a list and not to the
// user's documentation fails here.
//! The text of README.md from the first `from` to the following `to` ("" when either is missing).
std::string readme_between(const std::string& from, const std::string& to) {
  std::ifstream in(std::string(GRANMIX_SCENES_DIR) + "/../../README.md");
  const std::string readme((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t a = readme.find(from), b = readme.find(to, a);
  return a == std::string::npos || b == std::string::npos ? "" : readme.substr(a, b - a);
}

TEST(RunOutput, ReadmeNamesEveryTimeseriesColumn) {
  const std::string layout = readme_between("`/timeseries/`", "`/snapshots/");
  ASSERT_FALSE(layout.empty()) << "README.md next to apps/, with its /timeseries paragraph";
  ASSERT_EQ(timeseries_column_names().size(), run_columns().size() + analysis::state_measures().size());
  for (const std::string& c : timeseries_column_names())
    EXPECT_NE(layout.find("`" + c + "`"), std::string::npos) << c << " is not in README.md's /timeseries paragraph";
}

// And its /summary paragraph every result of the run's list (driver/run_results.hpp), which
// the study's summary.csv tabulates.
TEST(RunOutput, ReadmeNamesEveryRunResult) {
  const std::string layout = readme_between("- `/summary`", "The file is flushed");
  ASSERT_FALSE(layout.empty()) << "README.md next to apps/, with its /summary paragraph";
  for (const RunResultField& f : run_result_fields())
    EXPECT_NE(layout.find("`" + std::string(f.name) + "`"), std::string::npos)
        << f.name << " is not in README.md's /summary paragraph";
}

TEST(RunOutput, SettleOnlyWritesTheSettledBedAtTimeZero) {
  const std::string dir = scratch_dir();
  std::vector<std::string> args{"run"};
  args.insert(args.end(), kSmallRun.begin(), kSmallRun.end());
  args.insert(args.end(), {"--settle-only", "-o", "bed.h5"});
  const Result r = run_granmix(args, dir);
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.err.find("settling"), std::string::npos) << r.err;
  EXPECT_EQ(read_timeseries(dir + "/bed.h5", "t"), std::vector<double>{0.0});
  ASSERT_EQ(count_snapshots(dir + "/bed.h5"), 1u);
  EXPECT_EQ(read_snapshot(dir + "/bed.h5", 0).t, 0.0);
}

//! Translational and rotational kinetic energy and potential energy (height y above 0) of a
//! snapshot, summed here from its radii and velocities (solid spheres of the given density,
//! m = 4/3 pi rho r^3, I = 2/5 m r^2), independently of the program's bed_energies.
struct SnapshotEnergies {
  double kinetic = 0, rotational = 0, potential = 0;
};
SnapshotEnergies energies_of(const Snapshot& s, double density, double g) {
  SnapshotEnergies e;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double r = s.r[i], m = density * 4.0 / 3.0 * 3.14159265358979323846 * r * r * r, inertia = 0.4 * m * r * r;
    double v2 = 0, w2 = 0;
    for (int a = 0; a < 3; ++a) {
      v2 += s.v[3 * i + a] * s.v[3 * i + a];
      w2 += s.w[3 * i + a] * s.w[3 * i + a];
    }
    e.kinetic += 0.5 * m * v2;
    e.rotational += 0.5 * inertia * w2;
    e.potential += m * g * s.x[3 * i + 1];
  }
  return e;
}

// --settle-only settles: its bed is the inserted bed (the same particles) moved, the energy it
// holds is what its fall released (kinetic + rotational <= the potential energy lost, the rest
// dissipated), and the t = 0 row's energy columns are the snapshot's energies summed here.
// The inserted bed is the t = 0 snapshot of the same run without settling.
TEST(RunOutput, SettleOnlyBedIsTheInsertedBedSettledAndItsRowHoldsItsEnergies) {
  const std::string dir = scratch_dir();
  std::vector<std::string> args{"run"};
  args.insert(args.end(), kSmallRun.begin(), kSmallRun.end());
  std::vector<std::string> settled = args, inserted = args;
  settled.insert(settled.end(), {"--settle-only", "-q", "-o", "bed.h5"});
  inserted.insert(inserted.end(), {"--set", "time.settle=0", "--set", "time.duration=0.01", "-q", "-o", "inserted.h5"});
  ASSERT_EQ(run_granmix(settled, dir).rc, 0);
  ASSERT_EQ(run_granmix(inserted, dir).rc, 0);
  const Snapshot bed = read_snapshot(dir + "/bed.h5", 0), start = read_snapshot(dir + "/inserted.h5", 0);
  ASSERT_EQ(bed.size(), 200u);
  ASSERT_EQ(bed.id, start.id);
  EXPECT_TRUE(bitwise_equal(bed.r, start.r)) << "not the inserted particles";
  std::size_t moved = 0;
  for (std::size_t i = 0; i < 3 * bed.size(); ++i) moved += bed.x[i] != start.x[i];
  EXPECT_GT(moved, bed.size()) << "the settle moved (almost) nothing";

  const Scene scene = parse_scene(read_run_attributes(dir + "/bed.h5").scene);
  const double rho = scene.material.density, g = std::abs(scene.gravity[1]);
  ASSERT_GT(g, 0);
  const SnapshotEnergies e0 = energies_of(start, rho, g), e1 = energies_of(bed, rho, g);
  const double released = e0.potential - e1.potential;
  EXPECT_GT(released, 0) << "the bed did not fall";
  EXPECT_GT(e1.kinetic, 0);
  EXPECT_LE(e1.kinetic + e1.rotational, e0.kinetic + e0.rotational + released) << "energy from nowhere";
  // The row at t = 0: the same sums (rounding apart: the program's masses come from its own
  // arithmetic).
  const double ke = read_timeseries(dir + "/bed.h5", "kinetic_energy").at(0);
  const double rot = read_timeseries(dir + "/bed.h5", "rotational_energy").at(0);
  EXPECT_NEAR(ke, e1.kinetic, 1e-12 * e1.kinetic);
  EXPECT_NEAR(rot, e1.rotational, 1e-12 * e1.rotational + 1e-300);
  EXPECT_GT(e1.rotational, 0) << "no particle spins: the rotational column is not checked";
}

TEST(RunOutput, ZeroDurationOnlySettlesLikeSettleOnly) {
  const std::string dir = scratch_dir();
  std::vector<std::string> args{"run"};
  args.insert(args.end(), kSmallRun.begin(), kSmallRun.end());
  std::vector<std::string> zero = args, flag = args;
  zero.insert(zero.end(), {"--set", "time.duration=0", "-q", "-o", "zero.h5"});
  flag.insert(flag.end(), {"--settle-only", "-q", "-o", "flag.h5"});
  const Result a = run_granmix(zero, dir), b = run_granmix(flag, dir);
  ASSERT_EQ(a.rc, 0) << a.err;
  ASSERT_EQ(b.rc, 0) << b.err;
  EXPECT_EQ(read_timeseries(dir + "/zero.h5", "t"), std::vector<double>{0.0});
  ASSERT_EQ(count_snapshots(dir + "/zero.h5"), 1u);
  EXPECT_TRUE(bitwise_equal(read_snapshot(dir + "/zero.h5", 0).x, read_snapshot(dir + "/flag.h5", 0).x));
  // A run from that bed with time.duration = 0 would do nothing: refused, naming the key.
  const Result c = run_granmix({"run", "--initial", "zero.h5", "--set", "time.duration=0", "-o", "c.h5"}, dir);
  EXPECT_EQ(c.rc, 2) << c.err;
  EXPECT_NE(c.err.find("time.duration"), std::string::npos) << c.err;
}

TEST(RunOutput, ImpactSceneRuns) {
  const std::string dir = scratch_dir();
  const Result r =
      run_granmix({"run", std::string(GRANMIX_SCENES_DIR) + "/impact.toml", "--backend", "serial", "-q"}, dir);
  ASSERT_EQ(r.rc, 0) << r.err;
  const std::string file = dir + "/impact.h5";  // output.file of the scene, relative to the working folder
  const auto bar_x = read_timeseries(file, "bar_x");
  ASSERT_GT(bar_x.size(), 1000u);
  EXPECT_TRUE(std::isnan(bar_x.front()));  // no stirrer
  const auto ke = read_timeseries(file, "kinetic_energy");
  // Two spheres of r = 0.01 m, 700 kg/m^3, each at 0.5 m/s: 2 * 1/2 m v^2 before they meet;
  // afterwards less (damping) but they still part.
  const double m = 700 * 4.0 / 3.0 * M_PI * 1e-6;
  EXPECT_NEAR(ke.front(), 0.25 * m, 1e-12);
  EXPECT_LT(ke.back(), ke.front());
  EXPECT_GT(ke.back(), 0.1 * ke.front());
  const Snapshot last = read_last_snapshot(file);
  EXPECT_NEAR(last.t, 0.05, 1e-5);
  ASSERT_EQ(last.size(), 2u);
  EXPECT_LT(last.v[0], 0);  // rebounded
  EXPECT_GT(last.v[3], 0);
}

TEST(RunOutput, InitialStartsFromTheLastSnapshot) {
  const std::string dir = scratch_dir();
  std::vector<std::string> first{"run"};
  first.insert(first.end(), kSmallRun.begin(), kSmallRun.end());
  first.insert(first.end(), {"-q", "-o", "bed.h5"});
  ASSERT_EQ(run_granmix(first, dir).rc, 0);
  const Result r = run_granmix({"run", "--initial", "bed.h5", "--set", "particles.count=200", "--set",
                                "time.duration=0.01", "--threads", "1", "-o", "next.h5"},
                               dir);
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.err.find("time.settle ignored"), std::string::npos) << r.err;
  const Snapshot before = read_last_snapshot(dir + "/bed.h5");
  const Snapshot start = read_snapshot(dir + "/next.h5", 0);
  EXPECT_GT(before.t, 0.0);
  EXPECT_EQ(start.t, 0.0);
  EXPECT_TRUE(bitwise_equal(start.x, before.x));
  EXPECT_TRUE(bitwise_equal(start.v, before.v));
  EXPECT_TRUE(bitwise_equal(start.w, before.w));
  EXPECT_TRUE(bitwise_equal(start.r, before.r));
  EXPECT_TRUE(bitwise_equal(start.id, before.id));
  // Writing over the input is refused.
  EXPECT_EQ(run_granmix({"run", "--initial", "bed.h5", "-o", "./bed.h5"}, dir).rc, 2);
  EXPECT_EQ(count_snapshots(dir + "/bed.h5"), 4u);  // untouched
}

}  // namespace
}  // namespace granmix::apptest
