// A run starts from a settled bed's checkpoint with its contact history
// (`granmix run --initial-checkpoint`, how `granmix study` starts its runs): with the bed's
// forces it is the bed continued bit for bit (as --restart continues it), unlike a start from
// the bed's last snapshot; a run that changes the forces at rest re-settles first; a study's
// bed folder keeps the checkpoint and its runs start from it.
#include "app_test_support.hpp"

#include <scene/initial_state.hpp>
#include <io/h5_util.hpp>
#include <io/reader.hpp>
#include <scene/scene.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace granmix {
namespace {

namespace fs = std::filesystem;
using apptest::kSmallRun;
using apptest::read_text;
using apptest::run_granmix;
using apptest::scratch_dir;
using apptest::write_text;

std::vector<std::string> small(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), kSmallRun.begin(), kSmallRun.end());
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

//! Rows of the checkpoint's particle-particle history.
hsize_t pair_history_rows(const std::string& checkpoint) {
  h5::QuietErrors quiet;
  const h5::Handle file = h5::open_file(checkpoint, H5F_ACC_RDONLY);
  const h5::Handle group = h5::open_group(file.get(), "pair_history", checkpoint);
  const h5::Handle owner = h5::open_dataset(group.get(), "owner", checkpoint);
  return h5::dataset_dims(owner.get(), checkpoint, "/pair_history/owner").at(0);
}

//! A 200-particle bed settled for 0.1 s (long enough for particles to touch and their
//! tangential springs to load): dir/bed.h5 and dir/bed.checkpoint.h5.
void settle_bed(const std::string& dir) {
  const auto r = run_granmix(small({"run"}, {"--set", "time.settle=0.1", "--settle-only", "-q", "-o", "bed.h5"}), dir);
  ASSERT_EQ(r.rc, 0) << r.err;
  ASSERT_TRUE(fs::exists(dir + "/bed.checkpoint.h5"));
  ASSERT_GT(pair_history_rows(dir + "/bed.checkpoint.h5"), 0u);  // there is a history to keep or lose
}

TEST(InitialCheckpoint, ContinuesTheSettledBedBitForBitWithItsHistory) {
  const std::string dir = scratch_dir();
  settle_bed(dir);
  const auto a = run_granmix(
      small({"run"}, {"--set", "time.duration=0.03", "--initial-checkpoint", "bed.checkpoint.h5", "-q", "-o", "a.h5"}),
      dir);
  ASSERT_EQ(a.rc, 0) << a.err;
  const auto b =
      run_granmix({"run", "--restart", "bed.checkpoint.h5", "--set", "time.duration=0.03", "-q", "-o", "b.h5"}, dir);
  ASSERT_EQ(b.rc, 0) << b.err;
  const auto c =
      run_granmix(small({"run"}, {"--set", "time.duration=0.03", "--initial", "bed.h5", "-q", "-o", "c.h5"}), dir);
  ASSERT_EQ(c.rc, 0) << c.err;

  // t = 0 is the settled bed as it is.
  const Snapshot bed = read_last_snapshot(dir + "/bed.h5"), a0 = read_snapshot(dir + "/a.h5", 0);
  EXPECT_TRUE(same_bits(a0.x, bed.x));
  EXPECT_TRUE(same_bits(a0.v, bed.v));
  // The checkpoint's run continued (--restart) and a new run from it are the same run.
  const Snapshot ea = read_last_snapshot(dir + "/a.h5"), eb = read_last_snapshot(dir + "/b.h5"),
                 ec = read_last_snapshot(dir + "/c.h5");
  ASSERT_EQ(ea.t, eb.t);
  EXPECT_TRUE(same_bits(ea.x, eb.x));
  EXPECT_TRUE(same_bits(ea.v, eb.v));
  EXPECT_TRUE(same_bits(ea.w, eb.w));
  // From the last snapshot, with every tangential spring at zero, it is another run.
  EXPECT_FALSE(same_bits(ea.x, ec.x));
}

TEST(InitialCheckpoint, EnsembleMembersArePerturbedCopiesOfTheBed) {
  const std::string dir = scratch_dir();
  settle_bed(dir);
  const auto member = [&](const std::string& out, const std::vector<std::string>& keys) {
    std::vector<std::string> more = {"--set", "time.duration=0.03", "--initial-checkpoint", "bed.checkpoint.h5", "-o",
                                     out};
    for (const std::string& k : keys) more.insert(more.end(), {"--set", k});
    return run_granmix(small({"run"}, more), dir);
  };
  const auto plain = member("plain.h5", {});
  ASSERT_EQ(plain.rc, 0) << plain.err;
  const auto one = member("one.h5", {"ensemble.velocity_perturbation=1e-9", "ensemble.member=1"});
  ASSERT_EQ(one.rc, 0) << one.err;
  EXPECT_NE(one.err.find("note: ensemble member 1: initial velocities perturbed by up to 1e-09 m/s per component"),
            std::string::npos)
      << one.err;
  const auto again = member("again.h5", {"ensemble.velocity_perturbation=1e-9", "ensemble.member=1"});
  const auto two = member("two.h5", {"ensemble.velocity_perturbation=1e-9", "ensemble.member=2"});
  const auto zero = member("zero.h5", {"ensemble.velocity_perturbation=0", "ensemble.member=2"});
  ASSERT_EQ(again.rc, 0) << again.err;
  ASSERT_EQ(two.rc, 0) << two.err;
  ASSERT_EQ(zero.rc, 0) << zero.err;

  // t = 0: the bed's positions, its velocities moved by at most the amplitude, every one of them.
  const Snapshot bed = read_last_snapshot(dir + "/bed.h5"), one0 = read_snapshot(dir + "/one.h5", 0);
  EXPECT_TRUE(same_bits(one0.x, bed.x));
  ASSERT_EQ(one0.v.size(), bed.v.size());
  std::size_t moved = 0;
  for (std::size_t k = 0; k < bed.v.size(); ++k) {
    EXPECT_LE(std::fabs(one0.v[k] - bed.v[k]), 1e-9 * (1 + 1e-6)) << k;
    moved += one0.v[k] != bed.v[k];
  }
  EXPECT_EQ(moved, bed.v.size());
  // A member is a function of its number alone; members differ; amplitude 0 is the plain run.
  const Snapshot p = read_last_snapshot(dir + "/plain.h5"), a = read_last_snapshot(dir + "/one.h5"),
                 b = read_last_snapshot(dir + "/again.h5"), c = read_last_snapshot(dir + "/two.h5"),
                 z = read_last_snapshot(dir + "/zero.h5");
  EXPECT_TRUE(same_bits(a.x, b.x));
  EXPECT_TRUE(same_bits(a.v, b.v));
  EXPECT_FALSE(same_bits(a.v, c.v));
  EXPECT_FALSE(same_bits(a.v, p.v));
  EXPECT_TRUE(same_bits(z.x, p.x));
  EXPECT_TRUE(same_bits(z.v, p.v));
  // The run records its member in its resolved scene, so a study can tell its runs apart.
  const Scene resolved = parse_scene(read_root_string_attribute(dir + "/two.h5", "scene"), {}, "two.h5:/scene");
  EXPECT_EQ(resolved.ensemble.member, 2u);
  EXPECT_EQ(resolved.ensemble.velocity_perturbation, 1e-9);
}

TEST(InitialCheckpoint, ResettlesWhenTheForcesAtRestDiffer) {
  const std::string dir = scratch_dir();
  settle_bed(dir);
  const Snapshot bed = read_last_snapshot(dir + "/bed.h5");
  // Lighter particles: the bed springs up, so the run settles again before its t = 0.
  const auto r = run_granmix(
      small({"run"}, {"--set", "material.density=500", "--initial-checkpoint", "bed.checkpoint.h5", "-o", "light.h5"}),
      dir);
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.err.find("re-settling for at most time.resettle = 0.5 s first, as material.density differs"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(same_bits(read_snapshot(dir + "/light.h5", 0).x, bed.x));
  // time.resettle = 0: no re-settling, t = 0 is the bed as it is.
  const auto n = run_granmix(small({"run"}, {"--set", "material.density=500", "--set", "time.resettle=0",
                                             "--initial-checkpoint", "bed.checkpoint.h5", "-q", "-o", "as_is.h5"}),
                             dir);
  ASSERT_EQ(n.rc, 0) << n.err;
  EXPECT_TRUE(same_bits(read_snapshot(dir + "/as_is.h5", 0).x, bed.x));
  // The bed's own forces: no re-settling note.
  const auto same = run_granmix(small({"run"}, {"--initial-checkpoint", "bed.checkpoint.h5", "-o", "same.h5"}), dir);
  ASSERT_EQ(same.rc, 0) << same.err;
  EXPECT_NE(same.err.find("with its contact history"), std::string::npos) << same.err;
  EXPECT_EQ(same.err.find("re-settling"), std::string::npos) << same.err;
}

TEST(InitialCheckpoint, ResettleKeysAreTheForcesAtRest) {
  const Scene base = default_scene();
  EXPECT_TRUE(resettle_keys(base, base).empty());
  EXPECT_EQ(resettle_keys(base, default_scene({"material.density=500"})), std::vector<std::string>{"material.density"});
  // The walls' material defaults to the particles': both change.
  EXPECT_EQ(resettle_keys(base, default_scene({"material.friction=0.2"})),
            (std::vector<std::string>{"material.friction", "wall_material.friction"}));
  EXPECT_EQ(resettle_keys(base, default_scene({"material.youngs_modulus=6e6", "wall_material.youngs_modulus=1e7"})),
            std::vector<std::string>{"material.youngs_modulus"});
  EXPECT_EQ(resettle_keys(base, default_scene({"contact.normal=hertz"})), std::vector<std::string>{"contact.normal"});
  EXPECT_EQ(resettle_keys(base, default_scene({"physics.gravity=[0.0, -9.81, 0.0]"})),
            std::vector<std::string>{"physics.gravity"});
  // Damping acts only on moving contacts; the time, output and analysis keys not at all.
  EXPECT_TRUE(resettle_keys(base, default_scene({"material.damping_normal=50", "material.damping_tangential=50",
                                                 "time.duration=3", "analysis.rv=0.02"}))
                  .empty());
}

TEST(InitialCheckpoint, BadInputIsExit2NamingTheOption) {
  const std::string dir = scratch_dir();
  settle_bed(dir);
  struct Case {
    std::vector<std::string> args;
    std::string expect;
  };
  const Case cases[] = {
      {small({"run"}, {"--initial-checkpoint", "bed.h5", "-o", "o.h5"}), "--initial-checkpoint"},  // not a checkpoint
      {small({"run"}, {"--initial-checkpoint", "missing.h5", "-o", "o.h5"}), "missing.h5"},
      {small({"run"}, {"--initial", "bed.checkpoint.h5", "-o", "o.h5"}), "--initial-checkpoint"},  // the hint
      {small({"run"}, {"--initial", "bed.h5", "--initial-checkpoint", "bed.checkpoint.h5", "-o", "o.h5"}),
       "--initial-checkpoint"},
      {{"run", "--restart", "bed.checkpoint.h5", "--initial-checkpoint", "bed.checkpoint.h5"}, "--initial-checkpoint"},
      {small({"run"}, {"--initial-checkpoint", "bed.checkpoint.h5", "--set", "time.resettle=-1", "-o", "o.h5"}),
       "time.resettle"},
  };
  const std::string before = read_text(dir + "/bed.checkpoint.h5");
  for (const Case& c : cases) {
    const auto r = run_granmix(c.args, dir);
    EXPECT_EQ(r.rc, 2) << c.expect << ": " << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
  }
  EXPECT_EQ(read_text(dir + "/bed.checkpoint.h5"), before);  // the bed is never written
}

TEST(InitialCheckpoint, AStudyStartsItsRunsFromTheBedCheckpoint) {
  const std::string dir = scratch_dir();
  write_text(dir + "/s.toml", R"(
[study]
name = "start"
set = { "particles.count" = 30, "time.duration" = 0.02, "output.snapshot_interval" = 0.01 }

[settle]
set = { "time.settle" = 0.02 }

[[sweep]]
name = "mu"
vary = { "material.friction" = [0.5, 0.2] }
)");
  const auto r = run_granmix({"study", dir + "/s.toml", "--threads-per-job", "1", "--no-figures", "-o", dir + "/out"});
  ASSERT_EQ(r.rc, 0) << r.out << r.err;
  EXPECT_TRUE(fs::exists(dir + "/out/bed.checkpoint.h5"));
  const std::string same = read_text(dir + "/out/logs/mu_0.5.log"), lower = read_text(dir + "/out/logs/mu_0.2.log");
  EXPECT_NE(same.find("--initial-checkpoint: starting from " + dir + "/out/bed.checkpoint.h5 with its contact history"),
            std::string::npos)
      << same;
  EXPECT_EQ(same.find("re-settling"), std::string::npos) << same;
  EXPECT_NE(lower.find("as material.friction wall_material.friction differ from the checkpoint's scene"),
            std::string::npos)
      << lower;
  // Without the checkpoint the bed counts as not settled: the study settles it again.
  fs::remove(dir + "/out/bed.checkpoint.h5");
  const auto again = run_granmix({"study", dir + "/s.toml", "--settle-only", "-o", dir + "/out"});
  ASSERT_EQ(again.rc, 0) << again.out << again.err;
  EXPECT_NE(again.out.find("bed: settling"), std::string::npos) << again.out;
  EXPECT_TRUE(fs::exists(dir + "/out/bed.checkpoint.h5"));
}

}  // namespace
}  // namespace granmix
