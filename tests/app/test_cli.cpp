// Exit codes and messages of the granmix program: 0 success, 2 bad input, 1 other failures.
#include "app_test_support.hpp"

#include <driver/backend.hpp>
#include <io/reader.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace granmix::apptest {
namespace {

std::vector<std::string> small_run(std::vector<std::string> extra) {
  std::vector<std::string> args{"run"};
  args.insert(args.end(), kSmallRun.begin(), kSmallRun.end());
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

//! text holds prefix followed by a version "N.N.N" (no <regex>: GCC 12's -Wmaybe-uninitialized
//! false positive inside it breaks the warning-clean sanitizer build).
bool has_version_after(const std::string& text, const std::string& prefix) {
  for (std::size_t at = text.find(prefix); at != std::string::npos; at = text.find(prefix, at + 1)) {
    std::size_t i = at + prefix.size();
    int parts = 0;
    while (parts < 3) {
      const std::size_t start = i;
      while (i < text.size() && text[i] >= '0' && text[i] <= '9') ++i;
      if (i == start) break;
      ++parts;
      if (parts < 3 && (i >= text.size() || text[i++] != '.')) break;
    }
    if (parts == 3) return true;
  }
  return false;
}

TEST(Cli, UnknownCommandIsBadInput) {
  const Result r = run_granmix({"frobnicate"});
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("frobnicate"), std::string::npos) << r.err;
}

TEST(Cli, NoCommandIsBadInput) { EXPECT_EQ(run_granmix({}).rc, 2); }

TEST(Cli, UnknownFlagIsBadInput) {
  for (const auto& args : std::vector<std::vector<std::string>>{{"run", "--bogus"},
                                                                {"info", "--bogus"},
                                                                {"--bogus"},
                                                                {"run", "--threads", "0"},
                                                                {"run", "--threads", "two"},
                                                                {"run", "--backend", "cuda"},
                                                                {"run", "-o", ""},
                                                                {"run", "--set"},
                                                                {"run", "a.toml", "b.toml"}}) {
    const Result r = run_granmix(args);
    EXPECT_EQ(r.rc, 2) << args.back() << ": " << r.err;
    EXPECT_FALSE(r.err.empty());
  }
}

TEST(Cli, BadOverrideNamesTheKey) {
  struct Case {
    std::string set, key;
  };
  for (const Case& c : std::vector<Case>{{"time.durattion=1", "durattion"},
                                         {"time.duration=-1", "time.duration"},
                                         {"material.friction=abc", "material.friction"},
                                         {"nosuchtable.key=1", "nosuchtable"},
                                         {"time.duration", "time.duration"}}) {
    const Result r = run_granmix({"run", "--set", c.set});
    EXPECT_EQ(r.rc, 2) << c.set << ": " << r.err;
    EXPECT_NE(r.err.find(c.key), std::string::npos) << c.set << ": " << r.err;
  }
}

TEST(Cli, ZeroDurationWithNothingToSettleIsBadInput) {
  // time.duration = 0 only settles: without settling (time.settle = 0, or --initial) there is nothing to run.
  const Result r = run_granmix(small_run({"--set", "time.duration=0", "--set", "time.settle=0"}));
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("time.duration"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("time.settle"), std::string::npos) << r.err;
}

TEST(Cli, MissingSceneFileIsBadInput) {
  const Result r = run_granmix({"run", "no/such/scene.toml"});
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("no/such/scene.toml"), std::string::npos) << r.err;
}

TEST(Cli, BadInitialFileIsBadInput) {
  const std::string dir = scratch_dir();
  // A valid granmix file to truncate.
  const Result bed = run_granmix(small_run({"--settle-only", "-q", "-o", "bed.h5"}), dir);
  ASSERT_EQ(bed.rc, 0) << bed.err;
  const auto size = std::filesystem::file_size(dir + "/bed.h5");
  std::filesystem::copy_file(dir + "/bed.h5", dir + "/truncated.h5");
  std::filesystem::resize_file(dir + "/truncated.h5", size / 2);
  write_text(dir + "/text.h5", "x,y,z\n1,2,3\n");
  write_text(dir + "/empty.h5", "");
  for (const std::string name : {"missing.h5", "text.h5", "empty.h5", "truncated.h5"}) {
    const Result r = run_granmix(small_run({"--initial", name, "-o", "out.h5"}), dir);
    EXPECT_EQ(r.rc, 2) << name << ": " << r.err;
    EXPECT_NE(r.err.find(name), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--initial"), std::string::npos) << r.err;
  }
  // The good file is accepted.
  EXPECT_EQ(run_granmix(small_run({"--initial", "bed.h5", "-q", "-o", "out.h5"}), dir).rc, 0);
}

TEST(Cli, UnwritableOutputIsAFailure) {
  const Result r = run_granmix(small_run({"-o", "/nonexistent-granmix-dir/out.h5"}));
  EXPECT_EQ(r.rc, 1) << r.err;
  EXPECT_NE(r.err.find("/nonexistent-granmix-dir/out.h5"), std::string::npos) << r.err;
}

TEST(Cli, EngineErrorIsAFailureAndKeepsTheRowsSoFar) {
  // dt = 3 contact times: the contacts blow up and the engine raises an EngineError. The
  // start-up time-step check would refuse it; "warn" lets it run into the guard.
  const std::string dir = scratch_dir();
  const Result r =
      run_granmix(small_run({"--set", "time.dt=1e-3", "--set", "time.dt_check=warn", "--set", "time.settle=0", "--set",
                             "time.duration=5", "--set", "output.timeseries_interval=0.01", "-o", "x.h5"}),
                  dir);
  EXPECT_EQ(r.rc, 3) << r.err;
  EXPECT_NE(r.err.find("warning: time.dt = 0.001 s"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the simulation failed"), std::string::npos) << r.err;
  // The rows before the failure are on disk (they were buffered, not yet written in a block).
  const auto t = read_timeseries(dir + "/x.h5", "t");
  ASSERT_GE(t.size(), 2u);
  EXPECT_EQ(t[0], 0.0);
  EXPECT_EQ(t[1], 0.01);
  EXPECT_GE(count_snapshots(dir + "/x.h5"), 1u);
}

TEST(Cli, TimeStepAboveTheHardLimitIsRefused) {
  // dt = 3.4 contact times of the paper's smallest particles: exit 2 naming time.dt, its
  // value and the limit, before any output is made.
  const std::string dir = scratch_dir();
  const Result r = run_granmix(small_run({"--set", "time.dt=1e-3", "--set", "time.settle=0", "-o", "x.h5"}), dir);
  EXPECT_EQ(r.rc, 2) << r.err;
  EXPECT_NE(r.err.find("time.dt = 0.001 s"), std::string::npos) << r.err;
  // 0.2 x t_R = 5.28e-5 s for the smallest radius drawn (just above radius_min).
  EXPECT_NE(r.err.find("allowed: dt <= 5.28"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("time.dt_check"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/x.h5"));
}

TEST(Cli, PaperTimeStepPassesSilently) {
  const Result r =
      run_granmix(small_run({"--set", "time.settle=0", "--set", "time.duration=0.001", "-o", scratch_dir() + "/x.h5"}));
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
}

TEST(Cli, InfoPrintsVersions) {
  const Result r = run_granmix({"info"});
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("Kokkos " + kokkos_version()), std::string::npos) << r.out;
  EXPECT_TRUE(has_version_after(r.out, "Kokkos ")) << r.out;
  EXPECT_NE(r.out.find(std::string("granmix ") + granmix_version()), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(std::string("default backend: ") + to_string(default_backend())), std::string::npos) << r.out;
}

TEST(Cli, HelpOnEverySubcommand) {
  for (const auto& args : std::vector<std::vector<std::string>>{{"--help"}, {"run", "--help"}, {"info", "--help"}}) {
    const Result r = run_granmix(args);
    EXPECT_EQ(r.rc, 0) << args.front();
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << r.out;
  }
  EXPECT_NE(run_granmix({"run", "--help"}).out.find("--initial"), std::string::npos);
}

TEST(Cli, BackendThatIsNotBuiltIsBadInput) {
  if (backend_available(Backend::openmp)) {
    EXPECT_EQ(run_granmix(small_run({"--backend", "openmp", "--settle-only", "-q", "-o", scratch_dir() + "/a.h5"})).rc,
              0);
  } else {
    const Result r = run_granmix({"run", "--backend", "openmp"});
    EXPECT_EQ(r.rc, 2);
    EXPECT_NE(r.err.find("openmp"), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace granmix::apptest
