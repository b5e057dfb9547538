// `granmix study --emit-slurm`: the script's header and site settings, and the script run as a
// cluster user runs it, under a stand-in sbatch (slurm_stub/sbatch: jobs run at once, in order
// of submission, with Slurm's rules for log folders, arrays and dependencies), and run by hand
// with bash.
#include "app_test_support.hpp"
#include "study_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <regex>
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

int shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

//! Runs command in dir with the stand-in sbatch first on PATH; its records in dir/state.
int with_stub_slurm(const std::string& dir, const std::string& command) {
  return shell("cd '" + dir + "' && SLURM_STUB_STATE='" + dir + "/state' PATH='" GRANMIX_SLURM_STUB_DIR "':\"$PATH\" " +
               command);
}

//! The state column of a run's row in summary.csv; "" when there is no row.
std::string csv_state(const std::string& csv_path, const std::string& run) {
  const auto rows = studytest::read_csv(csv_path);
  const auto row = rows.find(run);
  return row == rows.end() ? "" : row->second.at("state");
}

//! The sbatch calls the stub recorded (arguments tab-separated), and the jobs' end states.
std::vector<std::string> sbatch_calls(const std::string& dir) { return lines_of(read_text(dir + "/state/calls")); }
std::string job_states(const std::string& dir) { return read_text(dir + "/state/jobs"); }

//! The tiny study and a run that fails in its child (exit 2: the floor raised under the bed),
//! first in the study's order, so array task 0.
std::string tiny_with_broken_run() {
  return std::string(studytest::kTinyStudy) + R"(
[[run]]
name = "broken"
set = { "domain.min" = [0.0, 0.02, 0.0], "stirrer.start" = [0.03, 0.02] }
)";
}

TEST(Slurm, HeaderHasTheSiteSettingsAndBadSettingsExitWith2NamingTheKey) {
  const std::string dir = scratch_dir();
  write_text(dir + "/tiny.toml", std::string(studytest::kTinyStudy) + R"(
[slurm]
time = "01:30:00"
memory = "4G"
partition = "short"
setup = ["module load hdf5", "export OMP_PROC_BIND=spread"]
)");
  const std::string script = dir + "/tiny.sbatch";
  const auto r =
      run_granmix({"study", dir + "/tiny.toml", "-o", dir + "/out", "--threads-per-job", "2", "--emit-slurm", script,
                   "--slurm", "account=proj42", "--slurm", "partition=long", "--set", "time.duration=0.04"});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("bash " + script), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir + "/out/bed.h5"));  // only the script: nothing runs
  EXPECT_TRUE(fs::is_directory(dir + "/out/logs/slurm"));
  ASSERT_EQ(shell("bash -n '" + script + "'"), 0);
  const std::string text = read_text(script);
  for (const char* line : {"\n#SBATCH --time=01:30:00\n", "\n#SBATCH --mem=4G\n", "\n#SBATCH --partition=long\n",
                           "\n#SBATCH --account=proj42\n", "\n#SBATCH --job-name=granmix-tiny\n"})
    EXPECT_NE(text.find(line), std::string::npos) << line << "\n" << text;
  // The setup lines before `set -u` (module scripts read unset variables), the array's
  // tasks listed for the user, --cpus-per-task on the jobs that run granmix.
  const auto setup = text.find("\nmodule load hdf5\nexport OMP_PROC_BIND=spread\n");
  ASSERT_NE(setup, std::string::npos) << text;
  EXPECT_LT(setup, text.find("set -euo pipefail"));
  EXPECT_NE(text.find("#   1 mu_0.5 (also: law_hooke_0.5)\n"), std::string::npos) << text;
  EXPECT_NE(text.find("--array=\"$tasks\" --cpus-per-task=2"), std::string::npos) << text;
  // Every job runs this study with the same --set (the runs' fingerprints depend on it).
  EXPECT_NE(text.find("\"$GRANMIX\" 'study' '" + dir + "/tiny.toml' '-o' '" + dir +
                      "/out' '--set' 'time.duration=0.04' \"$@\""),
            std::string::npos)
      << text;

  const std::vector<std::pair<std::vector<std::string>, std::string>> bad{
      {{"--slurm", "tim=1"}, "--slurm tim"},           {{"--slurm", "time=2h"}, "--slurm time"},
      {{"--slurm", "memory=lots"}, "--slurm memory"},  {{"--slurm", "partition=a b"}, "--slurm partition"},
      {{"--slurm", "noequals"}, "--slurm 'noequals'"}, {{"--collect-only", "--only", "mu_0.2"}, "exclude each other"},
      {{"--only", "mu_0.3"}, "--only 'mu_0.3'"},
  };
  for (const auto& [args, key] : bad) {
    SCOPED_TRACE(key);
    std::vector<std::string> a{"study", dir + "/tiny.toml", "-o", dir + "/out"};
    a.insert(a.end(), args.begin(), args.end());
    const auto b = run_granmix(a);
    EXPECT_EQ(b.rc, 2) << b.err;
    EXPECT_NE(b.err.find(key), std::string::npos) << b.err;
  }
  const auto allowed = run_granmix({"study", dir + "/tiny.toml", "--slurm", "tim=1"});
  EXPECT_NE(allowed.err.find("time, memory, partition, account, signal, setup"), std::string::npos) << allowed.err;
  write_text(dir + "/bad.toml", "[[run]]\nname = \"a\"\n[slurm]\ntime = \"1 hour\"\n");
  const auto in_file = run_granmix({"study", dir + "/bad.toml", "--emit-slurm", dir + "/bad.sbatch"});
  EXPECT_EQ(in_file.rc, 2);
  EXPECT_NE(in_file.err.find("slurm.time"), std::string::npos) << in_file.err;
  write_text(dir + "/bad.toml", "[[run]]\nname = \"a\"\n[slurm]\nqueue = \"x\"\n");
  const auto unknown = run_granmix({"study", dir + "/bad.toml", "--emit-slurm", dir + "/bad.sbatch"});
  EXPECT_EQ(unknown.rc, 2);
  EXPECT_NE(unknown.err.find("slurm.queue"), std::string::npos) << unknown.err;
  EXPECT_FALSE(fs::exists(dir + "/bad.sbatch"));
}

TEST(Slurm, SbatchRunsSettleArrayAndCollectAndResubmittingRunsOnlyTheFailedRun) {
  const std::string dir = scratch_dir();
  write_text(dir + "/tiny.toml", tiny_with_broken_run());
  const std::string script = dir + "/tiny.sbatch", out = dir + "/out";
  ASSERT_EQ(run_granmix({"study", dir + "/tiny.toml", "-o", out, "--emit-slurm", script, "--no-figures"}).rc, 0);
  // Nothing made by hand: plain sbatch, as a cluster user would.
  fs::remove_all(out);
  ASSERT_EQ(with_stub_slurm(dir, "sbatch '" + script + "' > submit.log 2>&1"), 0) << read_text(dir + "/submit.log");

  // The submission job submitted the settle, the array after it (afterok, killed if the
  // settle fails) and the collect after the array (afterany); it printed their ids.
  const auto calls = sbatch_calls(dir);
  ASSERT_EQ(calls.size(), 4u) << read_text(dir + "/state/calls");
  EXPECT_NE(calls[1].find("--job-name=granmix-tiny-settle"), std::string::npos) << calls[1];
  EXPECT_EQ(calls[1].find("--dependency"), std::string::npos) << calls[1];
  EXPECT_NE(calls[2].find("--array=0,1,2,3,4\t"), std::string::npos) << calls[2];
  EXPECT_NE(calls[2].find("--dependency=afterok:1002\t--kill-on-invalid-dep=yes"), std::string::npos) << calls[2];
  EXPECT_NE(calls[3].find("--dependency=afterany:1003"), std::string::npos) << calls[3];
  const std::string submit_log = read_text(dir + "/slurm-1001.out");
  for (const char* what : {"settle job 1002", "array job 1003", "collect job 1004", "squeue -j 1002,1003,1004"})
    EXPECT_NE(submit_log.find(what), std::string::npos) << what << "\n" << submit_log;
  EXPECT_NE(submit_log.find("bash " + script), std::string::npos) << submit_log;  // the user's file, not Slurm's copy
  EXPECT_NE(job_states(dir).find("1004 granmix-tiny-collect FAILED"), std::string::npos)
      << job_states(dir);  // broken failed

  // Each run's own log, its output checked before its marker; the failed run reported by the
  // collect, which ran nothing itself.
  for (const char* run : {"mu_0.2", "mu_0.5", "mu_1.0", "law_hertz_0.5"}) {
    EXPECT_TRUE(fs::exists(out + "/runs/" + run + ".done")) << run;
    EXPECT_TRUE(fs::exists(out + "/logs/" + std::string(run) + ".log")) << run;
    EXPECT_EQ(csv_state(out + "/summary.csv", run), "skipped") << run;
  }
  EXPECT_FALSE(fs::exists(out + "/runs/broken.done"));
  EXPECT_TRUE(fs::exists(out + "/runs/broken.failed"));
  EXPECT_EQ(csv_state(out + "/summary.csv", "broken"), "failed");
  {
    // Measured, not whole seconds: a fraction after the point (a loaded machine may take over 1 s).
    const std::string done = read_text(out + "/runs/mu_0.2.done");
    EXPECT_TRUE(std::regex_search(done, std::regex(R"(wall_seconds=[0-9]+\.[0-9]*[1-9])"))) << done;
  }
  const std::string collect_log = read_text(out + "/logs/slurm/collect-1004.log");
  EXPECT_NE(collect_log.find("unfinished broken: failed, exit status 2"), std::string::npos) << collect_log;
  EXPECT_NE(collect_log.find("array tasks 0)"), std::string::npos) << collect_log;
  EXPECT_EQ(collect_log.find("start"), std::string::npos) << collect_log;

  // The same results as a direct study, bit for bit.
  ASSERT_EQ(run_granmix({"study", dir + "/tiny.toml", "-o", dir + "/direct", "--jobs", "2", "--no-figures"}).rc, 1);
  for (const char* run : {"mu_0.2", "mu_1.0", "law_hertz_0.5"})
    EXPECT_EQ(apptest::summary_attribute(out + "/runs/" + run + ".h5", "P_B"),
              apptest::summary_attribute(dir + "/direct/runs/" + run + ".h5", "P_B"))
        << run;

  // Resubmission: no settle, an array of the failed run only, the others untouched.
  const auto stamp = fs::last_write_time(out + "/runs/mu_0.2.h5");
  ASSERT_EQ(with_stub_slurm(dir, "bash '" + script + "' > resubmit.log 2>&1"), 0) << read_text(dir + "/resubmit.log");
  const auto again = sbatch_calls(dir);
  ASSERT_EQ(again.size(), 6u) << read_text(dir + "/state/calls");
  EXPECT_NE(again[4].find("--array=0\t"), std::string::npos) << again[4];
  EXPECT_EQ(again[4].find("--dependency"), std::string::npos) << again[4];
  EXPECT_NE(again[5].find("--job-name=granmix-tiny-collect"), std::string::npos) << again[5];
  EXPECT_EQ(fs::last_write_time(out + "/runs/mu_0.2.h5"), stamp);
  EXPECT_NE(read_text(out + "/logs/slurm/task-1005_0.log").find("FAILED broken"), std::string::npos);
}

TEST(Slurm, ATimeLimitShorterThanTheRunsIsResumedByResubmittingToTheSameResults) {
  const std::string dir = scratch_dir();
  write_text(dir + "/slow.toml", R"(
[study]
name = "slow"
set = { "particles.count" = 200, "time.duration" = 3.0, "analysis.window" = [0.0, 100.0] }
[settle]
set = { "time.settle" = 0.05 }
[[sweep]]
name = "mu"
vary = { "material.friction" = [0.3, 0.9] }
)");
  // First the study never stopped, to compare with and to size the time limit: a run takes
  // about 5 s of one core here and several times that under a sanitizer, so a fixed limit
  // either never stops a task or never lets one get past its start. The runs one at a time,
  // as the array's tasks run; each task is given the signal after 1/2.5 of the slower run's
  // time (so a task that runs even 2.5 times faster than this is still stopped), and 3 s more
  // before the limit.
  ASSERT_EQ(run_granmix({"study", dir + "/slow.toml", "-o", dir + "/direct", "--jobs", "1", "--no-figures"}).rc, 0);
  const auto direct_rows = studytest::read_csv(dir + "/direct/summary.csv");
  double slowest = 0.0;
  for (const char* run : {"mu_0.3", "mu_0.9"})
    slowest = std::max(slowest, std::stod(direct_rows.at(run).at("wall_seconds")));
  const int signal_seconds = 3;
  const int limit_seconds = signal_seconds + std::max(2, static_cast<int>(std::lround(slowest / 2.5)));
  const std::string limit = std::to_string(limit_seconds / 60) + ":" + (limit_seconds % 60 < 10 ? "0" : "") +
                            std::to_string(limit_seconds % 60);

  const std::string script = dir + "/slow.sbatch", out = dir + "/out";
  ASSERT_EQ(run_granmix({"study", dir + "/slow.toml", "-o", out, "--emit-slurm", script, "--no-figures", "--slurm",
                         "time=" + limit, "--slurm", "signal=" + std::to_string(signal_seconds)})
                .rc,
            0);
  EXPECT_NE(read_text(script).find("#SBATCH --signal=B:TERM@3\n"), std::string::npos);
  int submissions = 0;
  auto finished = [&] {
    return csv_state(out + "/summary.csv", "mu_0.3") == "skipped" &&
           csv_state(out + "/summary.csv", "mu_0.9") == "skipped";
  };
  for (; submissions < 30 && !finished(); ++submissions)
    ASSERT_EQ(with_stub_slurm(dir, "bash '" + script + "' > submit.log 2>&1"), 0) << read_text(dir + "/submit.log");
  ASSERT_EQ(csv_state(out + "/summary.csv", "mu_0.3"), "skipped")
      << "time limit " << limit << ", a run never stopped took " << slowest << " s\n"
      << read_text(out + "/summary.csv");
  EXPECT_GT(submissions, 1);  // the time limit stopped a task at least once
  EXPECT_NE(job_states(dir).find(" granmix-slow TIMEOUT"), std::string::npos) << job_states(dir);
  const std::string done = read_text(out + "/runs/mu_0.3.done");
  EXPECT_NE(done.find("resumed="), std::string::npos) << done;
  // The same results as the study that was never stopped, bit for bit.
  for (const char* run : {"mu_0.3", "mu_0.9"})
    studytest::expect_same_output(out + "/runs/" + run + ".h5", dir + "/direct/runs/" + run + ".h5");
}

TEST(Slurm, AFailedSettleCancelsTheArrayAndTheCollectSaysSo) {
  const std::string dir = scratch_dir();
  write_text(dir + "/tiny.toml", studytest::kTinyStudy);
  const std::string script = dir + "/tiny.sbatch", out = dir + "/out";
  ASSERT_EQ(run_granmix({"study", dir + "/tiny.toml", "-o", out, "--emit-slurm", script, "--no-figures"}).rc, 0);
  write_text(out + "/.partial", "");  // a file where the settle makes its folder: the settle fails
  ASSERT_EQ(with_stub_slurm(dir, "bash '" + script + "' > submit.log 2>&1"), 0) << read_text(dir + "/submit.log");
  const std::string jobs = job_states(dir);
  EXPECT_NE(jobs.find("1001 granmix-tiny-settle FAILED"), std::string::npos) << jobs;
  EXPECT_NE(jobs.find("1002 granmix-tiny CANCELLED"), std::string::npos) << jobs;  // not PENDING for ever
  EXPECT_NE(jobs.find("1003 granmix-tiny-collect FAILED"), std::string::npos) << jobs;
  const std::string collect_log = read_text(out + "/logs/slurm/collect-1003.log");
  EXPECT_NE(collect_log.find("bed: not settled"), std::string::npos) << collect_log;
  EXPECT_NE(collect_log.find("4 of 4 runs unfinished"), std::string::npos) << collect_log;
  EXPECT_EQ(csv_state(out + "/summary.csv", "mu_0.2"), "not run");
}

TEST(Slurm, JobsRunByHandWithBashAndCollectRunsNothing) {
  const std::string dir = scratch_dir();
  write_text(dir + "/tiny.toml", studytest::kTinyStudy);
  const std::string script = dir + "/tiny.sbatch", out = dir + "/out";
  ASSERT_EQ(run_granmix({"study", dir + "/tiny.toml", "-o", out, "--emit-slurm", script, "--no-figures"}).rc, 0);
  ASSERT_EQ(shell("cd '" + dir + "' && bash '" + script + "' settle > settle.log 2>&1"), 0)
      << read_text(dir + "/settle.log");
  ASSERT_EQ(shell("cd '" + dir + "' && SLURM_ARRAY_TASK_ID=1 bash '" + script + "' > task.log 2>&1"), 0)
      << read_text(dir + "/task.log");
  EXPECT_TRUE(fs::exists(out + "/runs/mu_0.5.done"));
  // Again: finished, so skipped, and its marker kept (a resubmitted task does not redo it).
  ASSERT_EQ(shell("cd '" + dir + "' && SLURM_ARRAY_TASK_ID=1 bash '" + script + "' task > task2.log 2>&1"), 0);
  EXPECT_NE(read_text(dir + "/task2.log").find("skip mu_0.5"), std::string::npos) << read_text(dir + "/task2.log");
  EXPECT_EQ(shell("cd '" + dir + "' && SLURM_ARRAY_TASK_ID=7 bash '" + script + "' > bad.log 2>&1"), 2);
  const auto todo = run_granmix({"study", dir + "/tiny.toml", "-o", out, "--print-unfinished"});
  EXPECT_EQ(todo.out.rfind("settled\n0,2,3\n\nruns ", 0), 0u) << todo.out;
  EXPECT_EQ(shell("cd '" + dir + "' && bash '" + script + "' collect > collect.log 2>&1"), 1);
  const std::string collect = read_text(dir + "/collect.log");
  EXPECT_NE(collect.find("unfinished mu_0.2: not run"), std::string::npos) << collect;
  EXPECT_NE(collect.find("array tasks 0,2,3)"), std::string::npos) << collect;
  EXPECT_FALSE(fs::exists(out + "/runs/mu_0.2.h5"));
  EXPECT_EQ(csv_state(out + "/summary.csv", "mu_0.5"), "skipped");

  // A run added to the study file shifts the array indices: the old script refuses to submit.
  write_text(dir + "/tiny.toml", std::string(studytest::kTinyStudy) + "[[run]]\nname = \"a\"\n");
  EXPECT_EQ(with_stub_slurm(dir, "bash '" + script + "' > stale.log 2>&1"), 2);
  EXPECT_NE(read_text(dir + "/stale.log").find("write it again"), std::string::npos) << read_text(dir + "/stale.log");
  EXPECT_FALSE(fs::exists(dir + "/state/calls"));
}

}  // namespace
}  // namespace granmix
