// Claims (study/run_claim.hpp): a run that another process is working on is left to it by a
// collect, by a direct study and by an array task, which write none of its files.
#include "app_test_support.hpp"
#include "study_test_support.hpp"

#include <study/run_claim.hpp>

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <string>
#include <thread>

namespace granmix {
namespace {

namespace fs = std::filesystem;
using apptest::read_text;
using apptest::run_granmix;
using apptest::scratch_dir;
using apptest::write_text;

TEST(StudyClaims, AClaimedRunIsLeftAloneByCollectByTheStudyAndByATask) {
  const std::string dir = scratch_dir(), out = dir + "/out";
  write_text(dir + "/tiny.toml", studytest::kTinyStudy);
  const std::vector<std::string> study{"study", dir + "/tiny.toml", "-o", out, "--no-figures"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = study;
    a.insert(a.end(), extra.begin(), extra.end());
    return run_granmix(a);
  };
  ASSERT_EQ(with({"--only", "law_hooke_0.5"}).rc, 1);  // no bed yet: a task does not settle
  ASSERT_EQ(with({"--settle-only"}).rc, 0);
  ASSERT_EQ(with({"--only", "law_hooke_0.5"}).rc, 0);  // an alias: runs mu_0.5
  EXPECT_TRUE(fs::exists(out + "/runs/mu_0.5.done"));

  {
    // This test process plays the running array task of mu_0.2.
    const study::RunClaim task(out, "mu_0.2");
    ASSERT_EQ(task.state(), study::RunClaim::State::held);
    EXPECT_TRUE(study::claimed_elsewhere(out, "mu_0.2"));  // a flock belongs to its open file, not the process
    EXPECT_FALSE(study::claimed_elsewhere(out, "mu_1.0"));
    const auto collect = with({"--collect-only"});
    EXPECT_EQ(collect.rc, 1);
    EXPECT_NE(collect.out.find("unfinished mu_0.2: running"), std::string::npos) << collect.out;
    EXPECT_EQ(with({"--print-unfinished"}).out.rfind("settled\n2,3\n\nruns ", 0),
              0u);  // not mu_0.2 (index 0): it is running
    const auto direct = with({"--jobs", "2"});
    EXPECT_EQ(direct.rc, 1) << direct.out;
    EXPECT_NE(direct.out.find("leave mu_0.2 (another process is running it now)"), std::string::npos) << direct.out;
    EXPECT_NE(direct.out.find("skip mu_0.5"), std::string::npos) << direct.out;
    EXPECT_FALSE(fs::exists(out + "/.partial/mu_0.2"));
    EXPECT_FALSE(fs::exists(out + "/logs/mu_0.2.log"));
    const auto resubmitted = with({"--only", "mu_0.2"});
    EXPECT_EQ(resubmitted.rc, 1);
    EXPECT_FALSE(fs::exists(out + "/runs/mu_0.2.h5"));
  }
  // The claim is gone with its holder: the run can be done now.
  ASSERT_EQ(with({"--only", "mu_0.2"}).rc, 0);
  const auto collect = with({"--collect-only"});
  EXPECT_EQ(collect.rc, 0) << collect.out;
  EXPECT_EQ(collect.out.find("unfinished"), std::string::npos) << collect.out;
  EXPECT_FALSE(fs::exists(out + "/.partial"));
  // The collect draws the figures of what it finds (mu_0.5 under its alias law_hooke_0.5 too).
  const auto figures = run_granmix({"study", dir + "/tiny.toml", "-o", out, "--collect-only"});
  EXPECT_EQ(figures.rc, 0) << figures.out << figures.err;
  EXPECT_TRUE(fs::exists(out + "/figures/pi_mu.png"));
  EXPECT_TRUE(fs::exists(out + "/figures/table_law.csv"));
}

TEST(StudyClaims, ATaskStoppedBySigtermIsNamedByTheCollect) {
  const std::string dir = scratch_dir(), out = dir + "/out";
  write_text(dir + "/tiny.toml", studytest::kTinyStudy);
  // Long enough to be stopped while it runs (about 8 s; stopped within the first), as Slurm's time limit would.
  const std::vector<std::string> study{"study", dir + "/tiny.toml",  "-o", out, "--no-figures",
                                       "--set", "time.duration=10.0"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = study;
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  ASSERT_EQ(run_granmix(with({"--settle-only"})).rc, 0);
  const int pid = apptest::spawn_granmix(with({"--only", "mu_0.2"}), dir, dir + "/task.out", dir + "/task.err");
  const std::string log = out + "/logs/mu_0.2.log";
  for (int i = 0; i < 200 && !(fs::exists(log) && fs::file_size(log) > 0); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(fs::exists(log));
  ::kill(pid, SIGTERM);
  EXPECT_EQ(apptest::wait_child(pid, 60), 128 + SIGTERM) << read_text(dir + "/task.out");
  EXPECT_FALSE(fs::exists(out + "/runs/mu_0.2.h5"));
  const auto collect = run_granmix(with({"--collect-only"}));
  EXPECT_NE(
      collect.out.find("unfinished mu_0.2: failed, exit status 143 (SIGTERM: under Slurm, the time limit or scancel; "
                       "it resumes)"),
      std::string::npos)
      << collect.out;
  EXPECT_NE(collect.out.find("array tasks 0,1,2,3)"), std::string::npos) << collect.out;
}

}  // namespace
}  // namespace granmix
