// `granmix study --emit-slurm`: the job-array script (no cluster: bash -n, its range and
// commands, and its settle and one array task run locally, collected by `granmix study`).
#include "app_test_support.hpp"
#include "study_test_support.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <regex>
#include <string>

namespace granmix {
namespace {

namespace fs = std::filesystem;
using apptest::read_text;
using apptest::run_granmix;
using apptest::scratch_dir;
using apptest::write_text;

int shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(Slurm, ScriptIsValidBashWithOneArrayTaskPerDistinctRun) {
  const std::string dir = scratch_dir();
  write_text(dir + "/tiny.toml", studytest::kTinyStudy);
  const std::string script = dir + "/tiny.sbatch";
  const auto r = run_granmix({"study", dir + "/tiny.toml", "-o", dir + "/out", "--threads-per-job", "1", "--emit-slurm", script});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/out/bed.h5"));  // only the script: nothing runs
  ASSERT_EQ(shell("bash -n '" + script + "'"), 0);
  const std::string text = read_text(script);
  EXPECT_NE(text.find("\n#SBATCH --array=0-3\n"), std::string::npos) << text;  // 4 distinct runs
  EXPECT_NE(text.find("#SBATCH --cpus-per-task=1"), std::string::npos);
  // The settle is a job of its own that the array depends on.
  EXPECT_NE(text.find("--dependency=afterok:"), std::string::npos);
  EXPECT_NE(text.find("run '--set' 'analysis.window=[0.0, 100.0]'"), std::string::npos) << text;
  EXPECT_NE(text.find("--settle-only"), std::string::npos);
  // Each task: `granmix run <the run's overrides> --initial <bed>`.
  EXPECT_NE(text.find("\"$GRANMIX\" run \"$@\" --initial \"$OUT/bed.h5\""), std::string::npos) << text;
  int tasks = 0;
  const std::regex task_line(R"(\n  ([0-9]+)\) task '([^']+)' [0-9a-f]{16} (.*) ;;)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), task_line); it != std::sregex_iterator(); ++it) {
    EXPECT_EQ(std::stoi((*it)[1]), tasks);
    ++tasks;
  }
  EXPECT_EQ(tasks, 4);
  EXPECT_NE(text.find("1) task 'mu_0.5'"), std::string::npos);
  EXPECT_NE(text.find("'material.friction=0.5' ;;  # also: law_hooke_0.5"), std::string::npos) << text;
  EXPECT_NE(text.find("3) task 'law_hertz_0.5'"), std::string::npos);
  EXPECT_NE(text.find("'contact.normal=\"hertz\"'"), std::string::npos);

  // Run it here as Slurm would: the settle, then array task 1. `granmix study` then finds
  // mu_0.5 finished (the script writes the same marker) and runs only the other three.
  ASSERT_EQ(shell("cd '" + dir + "' && bash '" + script + "' settle > settle.log 2>&1"), 0) << read_text(dir + "/settle.log");
  ASSERT_EQ(shell("cd '" + dir + "' && SLURM_ARRAY_TASK_ID=1 bash '" + script + "' > task.log 2>&1"), 0)
      << read_text(dir + "/task.log");
  EXPECT_TRUE(fs::exists(dir + "/out/runs/mu_0.5.done"));
  EXPECT_NE(shell("cd '" + dir + "' && SLURM_ARRAY_TASK_ID=7 bash '" + script + "' > bad.log 2>&1"), 0);
  const auto collect = run_granmix({"study", dir + "/tiny.toml", "-o", dir + "/out", "--jobs", "2", "--no-figures"});
  ASSERT_EQ(collect.rc, 0) << collect.out << collect.err;
  EXPECT_NE(collect.out.find("bed: reusing"), std::string::npos) << collect.out;
  EXPECT_NE(collect.out.find("skip mu_0.5 "), std::string::npos) << collect.out;
  EXPECT_NE(collect.out.find("start mu_0.2"), std::string::npos) << collect.out;
}

}  // namespace
}  // namespace granmix
