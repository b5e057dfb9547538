// Checkpoint and restart of `granmix run`: a run continued from its checkpoint is bit for bit
// the uninterrupted run (snapshots and time series), rows written after a checkpoint are not
// duplicated, SIGINT/SIGTERM write a checkpoint and exit 130/143, and a run killed with
// SIGKILL leaves a readable output and a checkpoint that restarts to completion.
#include "app_test_support.hpp"

#include <analysis/state.hpp>
#include <io/checkpoint.hpp>
#include <driver/run_job.hpp>
#include <driver/stop_signal.hpp>
#include <io/h5_util.hpp>
#include <io/reader.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <numeric>
#include <thread>

namespace granmix::apptest {
namespace {

namespace fs = std::filesystem;

//! The small paper-scene run of kSmallRun with its duration replaced (a later --set of a key
//! replaces an earlier one).
std::vector<std::string> small_run(const std::string& duration, std::vector<std::string> extra) {
  std::vector<std::string> args{"run"};
  args.insert(args.end(), kSmallRun.begin(), kSmallRun.end());
  args.insert(args.end(), {"--set", "time.duration=" + duration, "-q"});
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

template <class T>
bool bitwise_equal(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

//! Every snapshot of `restarted` from index `first` on equals the snapshot of `reference` at
//! the same t (x, v, w, r, id bitwise); returns how many were compared.
std::size_t expect_snapshots_equal(const std::string& reference, const std::string& restarted, std::size_t first = 0) {
  std::vector<Snapshot> ref;
  for (std::size_t k = 0; k < count_snapshots(reference); ++k) ref.push_back(read_snapshot(reference, k));
  std::size_t compared = 0;
  for (std::size_t k = first; k < count_snapshots(restarted); ++k) {
    const Snapshot s = read_snapshot(restarted, k);
    const auto match = std::find_if(ref.begin(), ref.end(), [&s](const Snapshot& r) { return r.t == s.t; });
    if (match == ref.end()) {
      ADD_FAILURE() << restarted << ": snapshot " << k << " at t = " << s.t << " has no twin in " << reference;
      continue;
    }
    EXPECT_TRUE(bitwise_equal(s.x, match->x)) << "x at t = " << s.t;
    EXPECT_TRUE(bitwise_equal(s.v, match->v)) << "v at t = " << s.t;
    EXPECT_TRUE(bitwise_equal(s.w, match->w)) << "w at t = " << s.t;
    EXPECT_TRUE(bitwise_equal(s.r, match->r)) << "r at t = " << s.t;
    EXPECT_TRUE(bitwise_equal(s.id, match->id)) << "id at t = " << s.t;
    ++compared;
  }
  return compared;
}

//! Every /timeseries column of a equals b's rows [offset, offset + rows of a), bitwise.
void expect_timeseries_equal(const std::string& a, const std::string& b, std::size_t offset = 0) {
  ASSERT_EQ(timeseries_columns(a), timeseries_columns(b));
  for (const std::string& c : timeseries_columns(a)) {
    const auto va = read_timeseries(a, c), vb = read_timeseries(b, c);
    ASSERT_LE(offset + va.size(), vb.size()) << c;
    EXPECT_TRUE(bitwise_equal(va, std::vector<double>(vb.begin() + static_cast<std::ptrdiff_t>(offset),
                                                      vb.begin() + static_cast<std::ptrdiff_t>(offset + va.size()))))
        << c;
  }
}

// A restart continues from the checkpoint's state, not from t = 0: the runs are deterministic,
// so a re-run from the start would give the uninterrupted run's rows too. Here one particle's
// velocity in the checkpoint is changed by 1 mm/s (the checkpoint written again with the
// driver's own writer): the rows up to the checkpoint stay the reference's, and every row
// after it differs from the reference in the kinetic energy.
TEST(Restart, ContinuesFromTheCheckpointsStateNotFromTheStart) {
  const std::string dir = scratch_dir();
  ASSERT_EQ(run_granmix(small_run("0.08", {"-o", "ref.h5"}), dir).rc, 0);
  ASSERT_EQ(run_granmix(small_run("0.04", {"-o", "run.h5"}), dir).rc, 0);
  const std::string ckpt = dir + "/run.checkpoint.h5";
  Checkpoint c = read_checkpoint(ckpt);
  ASSERT_EQ(c.step, 4000);
  ASSERT_GT(c.particles.size(), 0);
  c.particles.v(0, 0) += 1e-3;
  write_checkpoint(ckpt, c);
  const Result rest = run_granmix(
      {"run", "--restart", "run.checkpoint.h5", "--set", "time.duration=0.08", "--threads", "1", "-q"}, dir);
  ASSERT_EQ(rest.rc, 0) << rest.err;
  const auto ke = read_timeseries(dir + "/run.h5", "kinetic_energy"),
             ref = read_timeseries(dir + "/ref.h5", "kinetic_energy");
  ASSERT_EQ(ke.size(), 9u);
  ASSERT_EQ(ref.size(), 9u);
  for (std::size_t k = 0; k <= 4; ++k) EXPECT_EQ(ke[k], ref[k]) << "row " << k << " (up to the checkpoint's)";
  for (std::size_t k = 5; k < 9; ++k)
    EXPECT_NE(ke[k], ref[k]) << "row " << k << ": the restart did not start from the checkpoint";
}

TEST(Restart, ContinuedRunIsBitwiseEqualToTheUninterruptedRun) {
  const std::string dir = scratch_dir();
  // Reference: 0.08 s in one go (snapshots at 0, 0.02, ..., 0.08; 9 rows).
  ASSERT_EQ(run_granmix(small_run("0.08", {"-o", "ref.h5"}), dir).rc, 0);
  // The same run stopped at 0.04 s (its end checkpoint), then continued to 0.08 s.
  const Result first = run_granmix(small_run("0.04", {"-o", "run.h5"}), dir);
  ASSERT_EQ(first.rc, 0) << first.err;
  ASSERT_TRUE(fs::exists(dir + "/run.checkpoint.h5"));
  EXPECT_NE(first.out.find("run.checkpoint.h5"), std::string::npos) << first.out;
  const Result rest = run_granmix(
      {"run", "--restart", "run.checkpoint.h5", "--set", "time.duration=0.08", "--threads", "1", "-q"}, dir);
  ASSERT_EQ(rest.rc, 0) << rest.err;

  const std::string ref = dir + "/ref.h5", run = dir + "/run.h5";
  EXPECT_EQ(count_snapshots(run), 5u);
  EXPECT_EQ(expect_snapshots_equal(ref, run), 5u);
  EXPECT_EQ(read_timeseries(run, "t").size(), 9u);
  expect_timeseries_equal(run, ref);
  // The restarted file records the scene it finished with, and its /summary covers every row.
  EXPECT_EQ(parse_scene(read_run_attributes(run).scene).time.duration, 0.08);
  EXPECT_EQ(summary_attribute(run, "P_B"), summary_attribute(ref, "P_B"));
  // The end checkpoint of the restart is at 0.08 s.
  const CheckpointHeader h = read_checkpoint_header(dir + "/run.checkpoint.h5");
  EXPECT_EQ(h.step, 8000);
}

// Doucet_position's reference (the t = 0 positions) goes through the checkpoint: the restarted
// rows above hold it bitwise; here it is there and not NaN.
TEST(Restart, TheCheckpointCarriesTheT0PositionsOfDoucetPosition) {
  const std::string dir = scratch_dir();
  ASSERT_EQ(run_granmix(small_run("0.04", {"-o", "run.h5"}), dir).rc, 0);
  const Checkpoint c = read_checkpoint(dir + "/run.checkpoint.h5");
  const Snapshot t0 = read_snapshot(dir + "/run.h5", 0);
  EXPECT_EQ(c.t0_id, t0.id);
  EXPECT_TRUE(bitwise_equal(c.t0_x, t0.x));
  for (const double d : read_timeseries(dir + "/run.h5", "Doucet_position")) EXPECT_FALSE(std::isnan(d));
  // A run without the index keeps no reference.
  ASSERT_EQ(run_granmix(small_run("0.02", {"-o", "off.h5", "--set", "analysis.doucet=false"}), dir).rc, 0);
  EXPECT_TRUE(read_checkpoint(dir + "/off.checkpoint.h5").t0_id.empty());
}

//! Makes a checkpoint and its output look like an older granmix's: the checkpoint without
//! /t0_positions and, with `columns`, the output's /timeseries and the checkpoint's row without
//! the mixing indices' columns (those after H_PB).
void as_older_granmix(const std::string& output, const std::string& checkpoint, bool columns) {
  Checkpoint c = read_checkpoint(checkpoint);
  c.t0_id.clear();
  c.t0_x.clear();
  if (columns) {
    const auto last = std::find(c.row_columns.begin(), c.row_columns.end(), "H_PB") + 1;
    const std::vector<std::string> dropped(last, c.row_columns.end());
    ASSERT_FALSE(dropped.empty());
    c.last_row.resize(static_cast<std::size_t>(last - c.row_columns.begin()));
    c.row_columns.erase(last, c.row_columns.end());
    h5::Handle file = h5::open_file(output, H5F_ACC_RDWR);
    h5::Handle ts = h5::open_group(file.get(), "timeseries", output);
    for (const std::string& name : dropped) ASSERT_GE(H5Ldelete(ts.get(), name.c_str(), H5P_DEFAULT), 0) << name;
  }
  write_checkpoint(checkpoint, c);
}

// A checkpoint of an older granmix has no t = 0 positions: the restart takes them from its
// output's snapshot 000000 (the same doubles), so Doucet_position continues bitwise; an output
// of an older granmix without the mixing indices' columns gains them, NaN in its earlier rows.
TEST(Restart, AnOlderCheckpointTakesTheT0PositionsFromItsOutput) {
  const std::string dir = scratch_dir();
  ASSERT_EQ(run_granmix(small_run("0.08", {"-o", "ref.h5"}), dir).rc, 0);
  ASSERT_EQ(run_granmix(small_run("0.04", {"-o", "run.h5"}), dir).rc, 0);
  as_older_granmix(dir + "/run.h5", dir + "/run.checkpoint.h5", false);
  Result rest =
      run_granmix({"run", "--restart", "run.checkpoint.h5", "--set", "time.duration=0.08", "--threads", "1"}, dir);
  ASSERT_EQ(rest.rc, 0) << rest.err;
  expect_timeseries_equal(dir + "/run.h5", dir + "/ref.h5");

  ASSERT_EQ(run_granmix(small_run("0.04", {"-o", "old.h5"}), dir).rc, 0);
  as_older_granmix(dir + "/old.h5", dir + "/old.checkpoint.h5", true);
  rest = run_granmix({"run", "--restart", "old.checkpoint.h5", "--set", "time.duration=0.08", "--threads", "1"}, dir);
  ASSERT_EQ(rest.rc, 0) << rest.err;
  EXPECT_NE(rest.err.find("was written by an older granmix"), std::string::npos) << rest.err;
  ASSERT_EQ(timeseries_columns(dir + "/old.h5"), timeseries_columns(dir + "/ref.h5"));
  for (const std::string& c : timeseries_columns(dir + "/ref.h5")) {
    const auto got = read_timeseries(dir + "/old.h5", c), want = read_timeseries(dir + "/ref.h5", c);
    ASSERT_EQ(got.size(), 9u) << c;
    const auto& measures = analysis::state_columns();
    const auto at = std::find(measures.begin(), measures.end(), c);
    const bool added = at != measures.end() && at - measures.begin() > 7;  // after H_PB
    for (std::size_t k = 0; k < 9; ++k) {
      if (added && k < 5)
        EXPECT_TRUE(std::isnan(got[k])) << c << " row " << k << ": written before the restart";
      else
        EXPECT_EQ(std::memcmp(&got[k], &want[k], sizeof got[k]), 0) << c << " row " << k;
    }
  }
  EXPECT_TRUE(std::isnan(summary_attribute(dir + "/old.h5", "NNM_mean")));  // the window holds the NaN rows
  EXPECT_EQ(summary_attribute(dir + "/old.h5", "NNM_final"), summary_attribute(dir + "/ref.h5", "NNM_final"));
}

// Where neither the checkpoint nor its output has them (the checkpoint moved away from its
// output), the run goes on and Doucet_position reads NaN from the restart on.
TEST(Restart, WithoutAnyT0PositionsDoucetPositionIsNaN) {
  const std::string dir = scratch_dir();
  ASSERT_EQ(run_granmix(small_run("0.04", {"-o", "run.h5"}), dir).rc, 0);
  as_older_granmix(dir + "/run.h5", dir + "/run.checkpoint.h5", false);
  fs::create_directories(dir + "/away");
  fs::rename(dir + "/run.checkpoint.h5", dir + "/away/run.checkpoint.h5");
  const Result rest = run_granmix(
      {"run", "--restart", "away/run.checkpoint.h5", "--set", "time.duration=0.08", "--threads", "1", "-o", "new.h5"},
      dir);
  ASSERT_EQ(rest.rc, 0) << rest.err;
  EXPECT_NE(rest.err.find("Doucet_position holds NaN"), std::string::npos) << rest.err;
  const auto d = read_timeseries(dir + "/new.h5", "Doucet_position");
  ASSERT_EQ(d.size(), 5u);
  for (const double v : d) EXPECT_TRUE(std::isnan(v));
  for (const double v : read_timeseries(dir + "/new.h5", "Doucet_radius")) EXPECT_FALSE(std::isnan(v));
}

// The same with velocity Verlet and the tangential start at the touch: the checkpoint carries
// what that scheme needs (its forces and torques of the last step, the contacts' history) and
// the restart takes the scheme and the start from the checkpoint's scene.
TEST(Restart, VerletWithTangentialStartFromTouchBitwiseEqual) {
  const std::string dir = scratch_dir();
  const std::vector<std::string> verlet{"--set", "integrator.scheme=\"verlet\"", "--set",
                                        "contact.tangential_start=\"touch\""};
  auto with_verlet = [&verlet](std::vector<std::string> extra) {
    extra.insert(extra.end(), verlet.begin(), verlet.end());
    return extra;
  };
  ASSERT_EQ(run_granmix(small_run("0.08", with_verlet({"-o", "ref.h5"})), dir).rc, 0);
  ASSERT_EQ(run_granmix(small_run("0.04", with_verlet({"-o", "run.h5"})), dir).rc, 0);
  ASSERT_EQ(read_checkpoint_header(dir + "/run.checkpoint.h5").step, 4000);
  const Result rest = run_granmix(
      {"run", "--restart", "run.checkpoint.h5", "--set", "time.duration=0.08", "--threads", "1", "-q"}, dir);
  ASSERT_EQ(rest.rc, 0) << rest.err;
  const std::string ref = dir + "/ref.h5", run = dir + "/run.h5";
  const Scene resumed = parse_scene(read_run_attributes(run).scene);
  EXPECT_EQ(resumed.integrator.scheme, IntegratorScheme::verlet);
  EXPECT_EQ(resumed.contact_tangential_start, TangentialStart::touch);
  EXPECT_EQ(expect_snapshots_equal(ref, run), 5u);
  expect_timeseries_equal(run, ref);
  // Not the Gear-6 run: the scheme reached the engine.
  ASSERT_EQ(run_granmix(small_run("0.08", {"-o", "gear.h5"}), dir).rc, 0);
  EXPECT_NE(read_timeseries(dir + "/gear.h5", "kinetic_energy").back(), read_timeseries(ref, "kinetic_energy").back());
}

// The same through stalls of the force-limited drive: with a limit of 0.5 N the 200-particle
// bed holds the bar back on both sides of the checkpoint, so the drive's own state (where the
// bar stands, the force it last felt) has to come back from the checkpoint.
TEST(Restart, ThroughStallsOfTheForceLimitedDriveBitwiseEqual) {
  const std::string dir = scratch_dir();
  const std::vector<std::string> limit{"--set", "stirrer.max_force=0.5", "--set", "stirrer.period=0.4"};
  auto with_limit = [&limit](std::vector<std::string> extra) {
    extra.insert(extra.end(), limit.begin(), limit.end());
    return extra;
  };
  ASSERT_EQ(run_granmix(small_run("0.08", with_limit({"-o", "ref.h5"})), dir).rc, 0);
  ASSERT_EQ(run_granmix(small_run("0.04", with_limit({"-o", "run.h5"})), dir).rc, 0);
  const Checkpoint c = read_checkpoint(dir + "/run.checkpoint.h5");
  EXPECT_GT(c.bar_drive.stalled_steps, 0) << "the limit acted before the checkpoint";
  EXPECT_LT(c.bar_drive.shift, 0.0) << "the bar stands behind its schedule";
  const Result rest = run_granmix(
      {"run", "--restart", "run.checkpoint.h5", "--set", "time.duration=0.08", "--threads", "1", "-q"}, dir);
  ASSERT_EQ(rest.rc, 0) << rest.err;
  const std::string ref = dir + "/ref.h5", run = dir + "/run.h5";
  EXPECT_EQ(expect_snapshots_equal(ref, run), 5u);
  expect_timeseries_equal(run, ref);
  const auto stalled = read_timeseries(run, "bar_stalled_steps");
  EXPECT_GT(std::accumulate(stalled.begin() + 5, stalled.end(), 0.0), 0.0) << "and after it";
  const auto position = read_timeseries(run, "bar_position"), schedule = read_timeseries(run, "bar_x");
  EXPECT_LT(position.back(), schedule.back());
}

TEST(Restart, IntoANewFileStartsAtTheCheckpoint) {
  const std::string dir = scratch_dir();
  ASSERT_EQ(run_granmix(small_run("0.08", {"-o", "ref.h5"}), dir).rc, 0);
  ASSERT_EQ(run_granmix(small_run("0.04", {"-o", "run.h5"}), dir).rc, 0);
  fs::create_directories(dir + "/elsewhere");
  const Result rest = run_granmix({"run", "--restart", "../run.checkpoint.h5", "--set", "time.duration=0.08",
                                   "--threads", "1", "-q", "-o", "next.h5"},
                                  dir + "/elsewhere");
  ASSERT_EQ(rest.rc, 0) << rest.err;
  const std::string next = dir + "/elsewhere/next.h5";
  // Snapshots at 0.04 (the checkpoint's state), 0.06, 0.08; rows from 0.04 on.
  EXPECT_EQ(count_snapshots(next), 3u);
  EXPECT_EQ(read_snapshot(next, 0).t, 0.04);
  EXPECT_EQ(expect_snapshots_equal(dir + "/ref.h5", next), 3u);
  EXPECT_EQ(read_timeseries(next, "t").size(), 5u);
  expect_timeseries_equal(next, dir + "/ref.h5", 4);
  EXPECT_TRUE(fs::exists(dir + "/elsewhere/next.checkpoint.h5"));
  EXPECT_EQ(count_snapshots(dir + "/run.h5"), 3u);  // the old output is untouched
}

TEST(Restart, RowsWrittenAfterTheCheckpointAreNotDuplicated) {
  const std::string dir = scratch_dir();
  ASSERT_EQ(run_granmix(small_run("0.08", {"-o", "ref.h5"}), dir).rc, 0);
  // A checkpoint at 0.03 s, kept aside; the run then goes on to 0.08 s past it, as an
  // interrupted run would have gone past its last checkpoint.
  ASSERT_EQ(run_granmix(small_run("0.03", {"-o", "run.h5"}), dir).rc, 0);
  fs::copy_file(dir + "/run.checkpoint.h5", dir + "/at-0.03.h5");
  ASSERT_EQ(
      run_granmix({"run", "--restart", "run.checkpoint.h5", "--set", "time.duration=0.08", "--threads", "1", "-q"}, dir)
          .rc,
      0);
  ASSERT_EQ(read_timeseries(dir + "/run.h5", "t").size(), 9u);
  // Restarting from the 0.03 s checkpoint cuts the file back to it and writes the rest again.
  const Result again =
      run_granmix({"run", "--restart", "at-0.03.h5", "--set", "time.duration=0.08", "--threads", "1", "-q"}, dir);
  ASSERT_EQ(again.rc, 0) << again.err;
  const std::string run = dir + "/run.h5";
  const auto t = read_timeseries(run, "t");
  ASSERT_EQ(t.size(), 9u);
  for (std::size_t i = 1; i < t.size(); ++i) EXPECT_GT(t[i], t[i - 1]);
  // Snapshots: 0, 0.02 and the end-of-run one at 0.03 before the checkpoint; 0.04 .. 0.08 after.
  ASSERT_EQ(count_snapshots(run), 6u);
  EXPECT_DOUBLE_EQ(read_snapshot(run, 2).t, 0.03);
  EXPECT_EQ(expect_snapshots_equal(dir + "/ref.h5", run, 3), 3u);
  expect_timeseries_equal(run, dir + "/ref.h5");
}

TEST(Restart, CheckpointHoldsTheWholeStateAndFollowsItsInterval) {
  const std::string dir = scratch_dir();
  RunOptions o;
  o.overrides = {"particles.count=200", "time.settle=0.02", "time.duration=0.05", "output.snapshot_interval=0.02",
                 "output.checkpoint_interval=0.02"};
  o.output_file = dir + "/run.h5";
  RunJob<Kokkos::Serial> job(resolve_scene(o), o);
  ASSERT_EQ(job.schedule().steps_per_checkpoint, 2000);
  ASSERT_EQ(job.checkpoint_file(), dir + "/run.checkpoint.h5");
  job.start();
  EXPECT_FALSE(fs::exists(job.checkpoint_file()));
  while (!job.done()) {
    job.advance_row();
    const std::int64_t step = job.simulation().step_count();
    if (step < 2000) {
      EXPECT_FALSE(fs::exists(job.checkpoint_file()));
      continue;
    }
    // After every row: the checkpoint is the last multiple of 2000 steps (the end: finish()).
    const Checkpoint c = read_checkpoint(job.checkpoint_file());
    EXPECT_EQ(c.step, std::min<std::int64_t>(step / 2000 * 2000, 4000));
    if (step != 4000) continue;
    // At its own step, the checkpoint is the engine's state: every field, bitwise.
    const auto host = job.simulation().host_state();
    int field = 0;
    host.for_each_field([&](const std::string& name, const auto& mine) {
      int k = 0;
      c.particles.for_each_field([&](const std::string& other, const auto& theirs) {
        if (k++ != field) return;
        EXPECT_EQ(name, other);
        ASSERT_EQ(mine.size(), theirs.size()) << name;
        EXPECT_EQ(std::memcmp(mine.data(), theirs.data(), mine.size() * sizeof(*mine.data())), 0) << name;
      });
      ++field;
    });
    EXPECT_EQ(field, 17);
    const PairHistory h = job.simulation().export_history();
    EXPECT_GT(h.owner.size(), 0u);
    EXPECT_EQ(c.history.owner, h.owner);
    EXPECT_EQ(c.history.partner, h.partner);
    EXPECT_TRUE(bitwise_equal(c.history.delta, h.delta));
    EXPECT_TRUE(c.bar_moving);
    EXPECT_EQ(c.next_row, 5);
    EXPECT_EQ(c.next_snapshot, 3);  // 0, 0.02, 0.04
    EXPECT_EQ(c.dt, 1e-5);
    EXPECT_TRUE(parse_scene(c.scene) == job.scene());
    EXPECT_EQ(c.row_columns, timeseries_column_names());
    EXPECT_EQ(c.last_row.size(), c.row_columns.size());
    EXPECT_EQ(c.last_row[0], 0.04);
    EXPECT_EQ(c.settle_steps, 2000);
  }
  job.finish();
  EXPECT_EQ(read_checkpoint_header(job.checkpoint_file()).step, 5000);
}

TEST(Restart, StopRequestWritesACheckpointAndStopsBetweenRows) {
  const std::string dir = scratch_dir();
  RunOptions o;
  o.overrides = {"particles.count=200", "time.settle=0", "time.duration=0.05"};
  o.output_file = dir + "/run.h5";
  RunJob<Kokkos::Serial> job(resolve_scene(o), o);
  job.start();
  job.advance_row();
  job.advance_row();
  request_stop(SIGTERM);
  const RunSummary s = job.run_remaining();
  request_stop(0);
  EXPECT_EQ(s.signal, SIGTERM);
  EXPECT_EQ(s.steps, 2000);
  EXPECT_EQ(s.checkpoint, dir + "/run.checkpoint.h5");
  EXPECT_EQ(read_checkpoint_header(s.checkpoint).step, 2000);
  EXPECT_EQ(read_timeseries(dir + "/run.h5", "t").size(), 3u);
}

TEST(Restart, SignalsWriteACheckpointAndExit128PlusSignal) {
  for (const int sig : {SIGINT, SIGTERM}) {
    const std::string dir = scratch_dir() + "/" + std::to_string(sig);
    fs::create_directories(dir);
    // Long enough never to finish on its own (30 s of simulated time, minutes of work).
    const int pid = spawn_granmix({"run", "--set", "particles.count=200", "--set", "time.settle=0", "--set",
                                   "time.duration=30", "--threads", "1", "-o", "run.h5"},
                                  dir, dir + "/out.txt", dir + "/err.txt");
    // The output exists once the handlers are in place and the run has started.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (!fs::exists(dir + "/run.h5") && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    ::kill(pid, sig);
    bool timed_out = false;
    const int rc = wait_child(pid, 60, &timed_out);
    ASSERT_FALSE(timed_out);
    const std::string err = read_text(dir + "/err.txt");
    EXPECT_EQ(rc, 128 + sig) << err;
    EXPECT_NE(err.find("continue with: granmix run --restart run.checkpoint.h5"), std::string::npos) << err;
    const CheckpointHeader h = read_checkpoint_header(dir + "/run.checkpoint.h5");
    const auto t = read_timeseries(dir + "/run.h5", "t");
    EXPECT_EQ(static_cast<std::int64_t>(t.size()), h.step / 1000 + 1);  // flushed up to the checkpoint's row
    const Result rest = run_granmix({"run", "--restart", "run.checkpoint.h5", "--set",
                                     "time.duration=" + std::to_string(h.step * 1e-5 + 0.02), "--threads", "1", "-q"},
                                    dir);
    EXPECT_EQ(rest.rc, 0) << rest.err;
  }
}

TEST(Restart, KillNineLeavesAReadableOutputAndARestartableCheckpoint) {
  const std::string dir = scratch_dir();
  // Snapshots every 3 rows, a checkpoint every 5 rows. The killed run is set to 60 s (6000
  // rows, minutes of wall time even in the Release build), so it is always still running when
  // the kill comes (0.15 s after its first checkpoint): the test never has to skip. The
  // restart then ends 0.05-0.2 s after the checkpoint, and so does the uninterrupted reference.
  const std::vector<std::string> args{"run",
                                      "--set",
                                      "particles.count=200",
                                      "--set",
                                      "time.settle=0",
                                      "--set",
                                      "output.snapshot_interval=0.03",
                                      "--set",
                                      "output.checkpoint_interval=0.05",
                                      "--threads",
                                      "1",
                                      "-q"};
  std::vector<std::string> run_args = args;
  run_args.insert(run_args.end(), {"--set", "time.duration=60", "-o", "run.h5"});
  const int pid = spawn_granmix(run_args, dir, dir + "/out.txt", dir + "/err.txt");
  const std::string ckpt = dir + "/run.checkpoint.h5";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(ckpt) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  std::this_thread::sleep_for(std::chrono::milliseconds(150));  // into the next rows, maybe a checkpoint write
  ::kill(pid, SIGKILL);
  const int rc = wait_child(pid, 60);
  ASSERT_TRUE(fs::exists(ckpt)) << read_text(dir + "/err.txt");
  ASSERT_EQ(rc, -SIGKILL) << "the 60 s run ended before the kill: " << read_text(dir + "/err.txt");

  // The output opens and reads up to its last flush: equal column lengths, whole snapshots.
  const std::string run = dir + "/run.h5";
  const auto t = read_timeseries(run, "t");
  ASSERT_GE(t.size(), 6u);
  for (const std::string& c : timeseries_columns(run)) EXPECT_EQ(read_timeseries(run, c).size(), t.size()) << c;
  const std::size_t snapshots = count_snapshots(run);
  ASSERT_GE(snapshots, 2u);
  EXPECT_EQ(read_last_snapshot(run).size(), 200u);
  // The checkpoint opens and restarts to completion; the result is the uninterrupted run's.
  const CheckpointHeader h = read_checkpoint_header(ckpt);
  EXPECT_EQ(h.step % 5000, 0);
  EXPECT_LE(static_cast<std::size_t>(h.step / 1000 + 1), t.size());
  // At least 0.05 s after the checkpoint, on a whole number of snapshot and checkpoint periods.
  const std::int64_t end_step = (h.step / 15000 + 1) * 15000 + (h.step % 15000 >= 10000 ? 15000 : 0);
  const std::string duration = "time.duration=" + std::to_string(static_cast<double>(end_step) * 1e-5);
  const Result rest =
      run_granmix({"run", "--restart", "run.checkpoint.h5", "--set", duration, "--threads", "1", "-q"}, dir);
  ASSERT_EQ(rest.rc, 0) << rest.err;
  std::vector<std::string> ref_args = args;
  ref_args.insert(ref_args.end(), {"--set", duration, "-o", "ref.h5"});
  ASSERT_EQ(run_granmix(ref_args, dir).rc, 0);
  const std::size_t rows = static_cast<std::size_t>(end_step / 1000 + 1);
  EXPECT_EQ(read_timeseries(run, "t").size(), rows);
  EXPECT_EQ(read_timeseries(dir + "/ref.h5", "t").size(), rows);
  const std::size_t ref_snapshots = count_snapshots(dir + "/ref.h5");
  EXPECT_EQ(ref_snapshots, static_cast<std::size_t>(end_step / 3000 + 1));
  EXPECT_EQ(count_snapshots(run), ref_snapshots);
  EXPECT_EQ(expect_snapshots_equal(dir + "/ref.h5", run), ref_snapshots);
  expect_timeseries_equal(run, dir + "/ref.h5");
  // Any temporary file of a checkpoint write the kill interrupted is left, never read.
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.find(".tmp-") != std::string::npos) {
      EXPECT_EQ(name.rfind("run.checkpoint.h5.tmp-", 0), 0u) << name;
    }
  }
}

TEST(Restart, BadRestartIsBadInput) {
  const std::string dir = scratch_dir();
  ASSERT_EQ(run_granmix(small_run("0.02", {"-o", "run.h5"}), dir).rc, 0);
  fs::copy_file(dir + "/run.checkpoint.h5", dir + "/truncated.h5");
  fs::resize_file(dir + "/truncated.h5", fs::file_size(dir + "/run.checkpoint.h5") / 2);
  write_text(dir + "/text.h5", "hello\n");
  struct Case {
    std::vector<std::string> args;
    std::string says;
  };
  const std::vector<Case> cases{
      {{"--restart", "missing.h5"}, "missing.h5"},
      {{"--restart", "text.h5"}, "text.h5"},
      {{"--restart", "truncated.h5"}, "truncated.h5"},
      {{"--restart", "run.h5"}, "not a granmix checkpoint"},  // an output file
      {{"--restart", "."}, "--restart"},
      {{"--restart", "run.checkpoint.h5"}, "not later"},  // already at its duration
      {{"--restart", "run.checkpoint.h5", "--set", "time.duration=0.01"}, "not later"},
      {{"--restart", "run.checkpoint.h5", "--set", "material.friction=0.1"}, "material.friction"},
      {{"--restart", "run.checkpoint.h5", "--set", "time.duration=abc"}, "time.duration"},
      {{"--restart", "run.checkpoint.h5", "--initial", "run.h5"}, "--initial"},
      {{"--restart", "run.checkpoint.h5", "--settle-only"}, "--settle-only"},
      {{"--restart", "run.checkpoint.h5", "scene.toml"}, "scene"},
      {{"--restart", "run.checkpoint.h5", "-o", "run.checkpoint.h5", "--set", "time.duration=1"}, "checkpoint"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args{"run", "--threads", "1"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const Result r = run_granmix(args, dir);
    EXPECT_EQ(r.rc, 2) << c.args.back() << ": " << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << c.args.back() << ": " << r.err;
  }
  // The output it continues is gone, or is another run's: refused, pointing to -o.
  fs::rename(dir + "/run.h5", dir + "/moved.h5");
  Result r = run_granmix({"run", "--restart", "run.checkpoint.h5", "--set", "time.duration=0.04", "-q"}, dir);
  EXPECT_EQ(r.rc, 2) << r.err;
  EXPECT_NE(r.err.find("-o NEW.h5"), std::string::npos) << r.err;
  ASSERT_EQ(run_granmix(small_run("0.03", {"--set", "particles.seed=2", "-o", "other.h5"}), dir).rc, 0);
  fs::copy_file(dir + "/other.h5", dir + "/run.h5");
  r = run_granmix({"run", "--restart", "run.checkpoint.h5", "--set", "time.duration=0.04", "-q"}, dir);
  EXPECT_EQ(r.rc, 2) << r.err;
  EXPECT_NE(r.err.find("not the output this checkpoint belongs to"), std::string::npos) << r.err;
  EXPECT_EQ(read_timeseries(dir + "/run.h5", "t").size(), 4u);  // refused before any change
  // With -o it goes on into a new file.
  r = run_granmix({"run", "--restart", "run.checkpoint.h5", "--set", "time.duration=0.04", "-q", "-o", "new.h5"}, dir);
  EXPECT_EQ(r.rc, 0) << r.err;
}

// After a guard trip the last good state continues with a changed limit: the guard's keys are
// the overrides a restart accepts besides time.duration and output.checkpoint_interval (they
// decide when a run stops, not its trajectory).
TEST(Restart, AfterAGuardTripTheGuardLimitsMayChange) {
  const std::string dir = scratch_dir();
  Result r = run_granmix(small_run("0.08", {"--set", "guard.max_overlap=0.01", "-o", "run.h5"}), dir);
  ASSERT_EQ(r.rc, 3) << r.err;
  ASSERT_NE(r.err.find("overlap"), std::string::npos) << r.err;
  const double t_trip = read_timeseries(dir + "/run.h5", "t").back();
  ASSERT_LT(t_trip, 0.08);
  r = run_granmix({"run", "--threads", "1", "-q", "--restart", "run.checkpoint.h5", "--set", "guard.max_overlap=2"},
                  dir);
  EXPECT_EQ(r.rc, 0) << r.err;
  const auto t = read_timeseries(dir + "/run.h5", "t");
  EXPECT_NEAR(t.back(), 0.08, 1e-9);
  // Without the change it trips again at once.
  r = run_granmix({"run", "--threads", "1", "-q", "--restart", "run.checkpoint.h5", "--set", "time.duration=0.2",
                   "--set", "guard.max_overlap=0.01", "-o", "again.h5"},
                  dir);
  EXPECT_EQ(r.rc, 3) << r.err;
}

}  // namespace
}  // namespace granmix::apptest
