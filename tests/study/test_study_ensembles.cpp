// Ensembles in a study ([study] members): members are perturbed copies, deterministic and
// different; the setting rows of summary.csv are the members' statistics; the figures draw
// bands and error bars. Runs that resume from their own checkpoints after SIGTERM and SIGKILL
// at random points end bitwise equal to runs never stopped, continuations included.
#include "app_test_support.hpp"
#include "study_test_support.hpp"

#include <study/ensemble_statistics.hpp>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <map>
#include <random>
#include <sstream>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

namespace granmix {
namespace {

namespace fs = std::filesystem;
using apptest::read_text;
using apptest::run_granmix;
using apptest::scratch_dir;
using apptest::write_text;
using studytest::read_csv;

//! Two members of three frictions; the bar's period short enough for two complete strokes.
const char* kEnsembleStudy = R"(
[study]
name = "ens"
members = 2
set = { "particles.count" = 30, "time.duration" = 0.04, "output.snapshot_interval" = 0.02, "analysis.window" = [0.0, 100.0], "ensemble.velocity_perturbation" = 1e-6, "stirrer.period" = 0.04, "stirrer.stroke" = 0.002 }

[settle]
set = { "time.settle" = 0.02 }

[[sweep]]
name = "mu"
vary = { "material.friction" = [0.2, 0.5, 1.0] }

[[figure]]
name = "pi_mu"
kind = "pi"
runs = ["mu_0.2", "mu_1.0"]

[[figure]]
name = "Y_mu"
kind = "Y"
runs = ["mu_0.2", "mu_1.0"]

[[figure]]
name = "fit_mu"
kind = "fit"
runs = ["mu_0.2", "mu_0.5", "mu_1.0"]
x = "material.friction"

[[figure]]
name = "table_mu"
kind = "table"
runs = ["mu_0.2", "mu_0.5", "mu_1.0"]
rows = "material.friction"
columns = "contact.normal"
)";

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out(1);
  for (char c : line)
    if (c == sep)
      out.emplace_back();
    else
      out.back().push_back(c);
  return out;
}

double bits_of(const std::string& file) { return apptest::summary_attribute(file, "P_B"); }

TEST(StudyEnsembles, MembersArePerturbedCopiesAndTheSettingRowsAreTheirStatistics) {
  const std::string dir = scratch_dir();
  write_text(dir + "/ens.toml", kEnsembleStudy);
  const auto r = run_granmix({"study", dir + "/ens.toml", "--jobs", "2", "-o", dir + "/out"});
  ASSERT_EQ(r.rc, 0) << r.out << r.err;
  // N outputs per setting, each its own run.
  for (const char* s : {"mu_0.2", "mu_0.5", "mu_1.0"})
    for (const char* m : {"_m1", "_m2"}) {
      EXPECT_TRUE(fs::exists(dir + "/out/runs/" + s + m + ".h5")) << s << m;
      EXPECT_TRUE(fs::exists(dir + "/out/results/" + s + m + ".h5")) << s << m;
    }
  // Different from each other; the same member again (another folder) bitwise the same.
  EXPECT_NE(bits_of(dir + "/out/runs/mu_0.5_m1.h5"), bits_of(dir + "/out/runs/mu_0.5_m2.h5"));
  ASSERT_EQ(run_granmix({"study", dir + "/ens.toml", "-o", dir + "/again", "--only", "mu_0.5_m1"}).rc, 1);  // no bed
  ASSERT_EQ(run_granmix({"study", dir + "/ens.toml", "-o", dir + "/again", "--settle-only"}).rc, 0);
  ASSERT_EQ(run_granmix({"study", dir + "/ens.toml", "-o", dir + "/again", "--only", "mu_0.5_m1"}).rc, 0);
  studytest::expect_same_output(dir + "/out/runs/mu_0.5_m1.h5", dir + "/again/runs/mu_0.5_m1.h5");

  // The setting row: mean, standard error, smallest and largest of its member rows, by hand.
  const auto csv = read_csv(dir + "/out/summary.csv");
  for (const char* s : {"mu_0.2", "mu_0.5", "mu_1.0"}) {
    SCOPED_TRACE(s);
    const auto& row = csv.at(s);
    EXPECT_EQ(row.at("member"), "all");
    EXPECT_EQ(row.at("members"), "2");
    for (const char* column : {"P_B_cm_s", "P_B_x_cm_s", "Y_small_final", "Y_large_mean", "P_B_stroke_sem_cm_s"}) {
      const double a = std::stod(csv.at(std::string(s) + "_m1").at(column));
      const double b = std::stod(csv.at(std::string(s) + "_m2").at(column));
      const double mean = (a + b) / 2, sem = std::fabs(a - b) / 2;  // sd = |a - b| / sqrt(2), over sqrt(2)
      EXPECT_NEAR(std::stod(row.at(column)), mean, 1e-7 * std::fabs(mean)) << column;
      EXPECT_NEAR(std::stod(row.at(std::string(column) + "_sem")), sem, 1e-7 * std::fabs(mean)) << column;
      EXPECT_EQ(std::stod(row.at(std::string(column) + "_min")), std::min(a, b)) << column;
      EXPECT_EQ(std::stod(row.at(std::string(column) + "_max")), std::max(a, b)) << column;
    }
    EXPECT_EQ(row.at("jammed"), "0");
    EXPECT_EQ(csv.at(std::string(s) + "_m1").at("member"), "1");
  }
  // Stroke by stroke: two complete strokes per run.
  const std::string strokes = read_text(dir + "/out/strokes.csv");
  EXPECT_NE(strokes.find("mu_0.2_m1,mu_0.2,1,1,0.02,0.04,"), std::string::npos) << strokes;

  // The figures: bands (drawn), error bars and the weighted line from the setting rows.
  for (const char* f : {"pi_mu.png", "Y_mu.png", "fit_mu.png", "fit_mu_fit.csv", "table_mu.md"})
    EXPECT_TRUE(fs::exists(dir + "/out/figures/" + f)) << f << "\n" << r.out << r.err;
  const std::string table = read_text(dir + "/out/figures/table_mu.md");
  const std::string mean = csv.at("mu_0.5").at("P_B_cm_s");
  EXPECT_NE(table.find(" ± "), std::string::npos) << table;
  const auto fit = split(split(read_text(dir + "/out/figures/fit_mu_fit.csv"), '\n').at(1), ',');
  ASSERT_EQ(fit.size(), 9u);
  EXPECT_EQ(fit[6], "1");  // weighted
  // The weighted least-squares line through the setting rows (x, mean, 1/sem^2), by hand.
  double sw = 0, swx = 0, swy = 0, swxx = 0, swxy = 0;
  for (const auto& [x, s] :
       std::vector<std::pair<double, std::string>>{{0.2, "mu_0.2"}, {0.5, "mu_0.5"}, {1.0, "mu_1.0"}}) {
    const double y = std::stod(csv.at(s).at("P_B_cm_s")), e = std::stod(csv.at(s).at("P_B_cm_s_sem"));
    const double w = 1 / (e * e);
    sw += w, swx += w * x, swy += w * y, swxx += w * x * x, swxy += w * x * y;
  }
  const double det = sw * swxx - swx * swx;
  const double slope = (sw * swxy - swx * swy) / det, intercept = (swxx * swy - swx * swxy) / det;
  double chi2 = 0;  // the scatter about the line in units of the error bars, 1 degree of freedom
  for (const auto& [x, s] :
       std::vector<std::pair<double, std::string>>{{0.2, "mu_0.2"}, {0.5, "mu_0.5"}, {1.0, "mu_1.0"}}) {
    const double y = std::stod(csv.at(s).at("P_B_cm_s")), e = std::stod(csv.at(s).at("P_B_cm_s_sem"));
    chi2 += (y - slope * x - intercept) * (y - slope * x - intercept) / (e * e);
  }
  const double slope_se = std::sqrt(sw / det * std::max(1.0, chi2));
  EXPECT_NEAR(std::stod(fit[1]), slope, 1e-5 * std::fabs(slope) + 1e-9);
  EXPECT_NEAR(std::stod(fit[2]), slope_se, 1e-5 * slope_se);
  EXPECT_NEAR(std::stod(fit[7]), chi2, 1e-5 * chi2 + 1e-12);
}

TEST(StudyEnsembles, StatisticsAndTheJammedRule) {
  const study::MemberStatistics s = study::member_statistics({1.0, 2.0, 4.0, NAN});
  EXPECT_EQ(s.count, 3u);
  EXPECT_DOUBLE_EQ(s.mean, 7.0 / 3);
  // sd^2 = ((1 - 7/3)^2 + (2 - 7/3)^2 + (4 - 7/3)^2) / 2 = 7/3; sem = sqrt(7/3 / 3).
  EXPECT_DOUBLE_EQ(s.sem, std::sqrt(7.0 / 9));
  EXPECT_EQ(s.min, 1.0);
  EXPECT_EQ(s.max, 4.0);
  EXPECT_TRUE(std::isnan(study::member_statistics({3.0}).sem));
  // Below half the median: jammed. The median of 0.2, 1.0, 1.1 is 1.0.
  EXPECT_EQ(study::jammed_members({0.2, 1.0, 1.1}), (std::vector<bool>{true, false, false}));
  EXPECT_EQ(study::jammed_members({0.5, 1.0, 1.1}), (std::vector<bool>{false, false, false}));  // 0.5 is not below
  // An even count: the median is the mean of the middle two (0.9 and 1.1: 1.0).
  EXPECT_EQ(study::jammed_members({0.45, 1.1, 0.9, NAN, 2.0}), (std::vector<bool>{true, false, false, false, false}));
}

// A continuation runs the scene its plan says, also where the restart moves the window with the
// duration (a window of [0, duration]): it counts as finished afterwards.
TEST(StudyResume, AContinuationIsFinishedWithTheWindowItsRestartFollows) {
  const std::string dir = scratch_dir();
  write_text(dir + "/cont.toml", R"(
[study]
set = { "particles.count" = 30, "time.duration" = 0.04, "analysis.window" = [0.0, 0.04] }
[settle]
set = { "time.settle" = 0.02 }
[[run]]
name = "base"
[[run]]
name = "long"
continues = "base"
set = { "time.duration" = 0.08 }
)");
  const std::vector<std::string> study{"study", dir + "/cont.toml", "-o", dir + "/out", "--no-figures"};
  const auto first = run_granmix(study);
  ASSERT_EQ(first.rc, 0) << first.out << first.err;
  const auto again = run_granmix(study);
  ASSERT_EQ(again.rc, 0) << again.out << again.err;
  EXPECT_NE(again.out.find("skip long (finished earlier)"), std::string::npos) << again.out;
  // Its P_B over the window that followed the duration.
  EXPECT_EQ(apptest::summary_attribute(dir + "/out/runs/long.h5", "t2"), 0.08);
}

//! A study whose runs take a few seconds, with checkpoints every 0.1 s and one continuation
//! (the paper's bar, which moves away from the near wall for its first 10 s: a shallow bed of
//! 200 wedged between the bar and the wall at a stroke's end throws particles out of the box).
const char* kResumeStudy = R"(
[study]
name = "resume"
members = 2
set = { "particles.count" = 200, "time.duration" = 1.2, "output.checkpoint_interval" = 0.1, "analysis.window" = [0.0, 100.0], "ensemble.velocity_perturbation" = 1e-6 }

[settle]
set = { "time.settle" = 0.05 }

[[sweep]]
name = "mu"
vary = { "material.friction" = [0.3, 0.9] }

[[run]]
name = "long"
continues = "mu_0.3"
members = 1
set = { "time.duration" = 1.8 }
)";

TEST(StudyResume, RunsStoppedAtRandomPointsEndBitwiseEqualToRunsNeverStopped) {
  const std::string dir = scratch_dir();
  write_text(dir + "/resume.toml", kResumeStudy);
  const std::vector<std::string> ref{"study", dir + "/resume.toml", "--jobs", "2", "-o", dir + "/ref", "--no-figures"};
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(run_granmix(ref).rc, 0);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // Stopped again and again, at random times (SIGTERM to the study, or SIGKILL to it and its
  // children: the loss of the machine), until it finishes. The first stop comes a little
  // after the first checkpoint of a run exists, so that whatever the machine's load (the
  // reference's time above may be measured slower than the attempts run) one run resumes.
  std::mt19937 random(20261223);
  std::uniform_real_distribution<double> when(0.1 * seconds, 0.5 * seconds), after_checkpoint(0.0, 0.1 * seconds);
  const std::vector<std::string> cut{"study", dir + "/resume.toml", "--jobs", "2", "-o", dir + "/cut", "--no-figures"};
  auto a_checkpoint_exists = [&] {
    std::error_code ec;
    for (fs::recursive_directory_iterator it(dir + "/cut/.partial", ec), end; !ec && it != end; it.increment(ec)) {
      const std::string name = it->path().filename().string();
      const fs::path folder = it->path().parent_path();  // a run's: .partial/NAME/run/
      if (folder.filename() == "run" && folder.parent_path().filename() != "bed" && name.size() > 14 &&
          name.compare(name.size() - 14, 14, ".checkpoint.h5") == 0)
        return true;
    }
    return false;
  };
  int resumed = 0, stopped = 0;
  for (int attempt = 0; attempt < 40; ++attempt) {
    const int pid = apptest::spawn_granmix(cut, dir, dir + "/cut.out", dir + "/cut.err");
    const bool kill9 = attempt % 2 == 1;
    int status = 0;
    bool ended = false;
    if (attempt == 0) {
      while (!a_checkpoint_exists()) {
        if (::waitpid(pid, &status, WNOHANG) == pid) {
          ended = true;
          break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
    }
    const auto wait = std::chrono::duration<double>(attempt == 0 ? after_checkpoint(random) : when(random));
    const auto until = std::chrono::steady_clock::now() + wait;
    while (!ended && std::chrono::steady_clock::now() < until)
      if (::waitpid(pid, &status, WNOHANG) == pid) {
        ended = true;
        break;
      } else {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
    if (!ended) {
      if (kill9) {
        ::kill(pid, SIGKILL);
        // The children (each in its own process group) die with the machine too.
        // ("[.]" so that the pattern does not match the shell that runs pkill.)
        [[maybe_unused]] const int rc =
            std::system(("pkill -KILL -f -- '" + dir + "/cut/[.]partial' > /dev/null 2>&1").c_str());
      } else {
        ::kill(pid, SIGTERM);
      }
      ::waitpid(pid, &status, 0);
      // What a kill inside a checkpoint's write leaves (it writes a temporary file and renames
      // it): a partial temporary file beside the last complete checkpoint.
      if (kill9 && fs::exists(dir + "/cut/.partial"))
        for (const auto& run : fs::directory_iterator(dir + "/cut/.partial"))
          for (const auto& f : fs::directory_iterator(run.path() / "run"))
            if (f.path().string().size() > 14 &&
                f.path().string().compare(f.path().string().size() - 14, 14, ".checkpoint.h5") == 0) {
              const std::string tmp = f.path().string() + ".tmp-999999";
              fs::copy_file(f.path(), tmp, fs::copy_options::overwrite_existing);
              fs::resize_file(tmp, fs::file_size(tmp) / 2);
            }
    }
    const std::string out = read_text(dir + "/cut.out");
    for (std::size_t at = out.find("resume "); at != std::string::npos; at = out.find("resume ", at + 1)) ++resumed;
    if (!ended && !kill9) {  // the runs a SIGTERM stopped are reported as stopped, not failed
      EXPECT_EQ(out.find("FAILED "), std::string::npos) << out;
      for (std::size_t at = out.find("] stopped "); at != std::string::npos; at = out.find("] stopped ", at + 1))
        ++stopped;
    }
    if (ended && WIFEXITED(status) && WEXITSTATUS(status) == 0) break;
  }
  ASSERT_EQ(run_granmix(cut).rc, 0);
  EXPECT_GT(resumed, 0) << "no run was ever resumed: stop later";
  EXPECT_GT(stopped, 0) << "no SIGTERM stopped a run";
  // A resumed run continued its own checkpoint (its child says so in its log), and its marker
  // names the times it resumed from.
  int continued = 0;
  for (const char* run : {"mu_0.3_m1", "mu_0.3_m2", "mu_0.9_m1", "mu_0.9_m2", "long_m1"}) {
    const std::string marker = read_text(dir + "/cut/runs/" + run + ".done");
    if (marker.find("resumed=") == std::string::npos) continue;
    ++continued;
    EXPECT_NE(read_text(dir + "/cut/logs/" + run + ".log").find("--restart: continuing from"), std::string::npos)
        << run;
  }
  EXPECT_GT(continued, 0);
  for (const char* run : {"mu_0.3_m1", "mu_0.3_m2", "mu_0.9_m1", "mu_0.9_m2", "long_m1"}) {
    studytest::expect_same_output(dir + "/ref/runs/" + run + ".h5", dir + "/cut/runs/" + run + ".h5");
    studytest::expect_same_output(dir + "/ref/results/" + run + ".h5", dir + "/cut/results/" + run + ".h5");
  }
  // The study's tables too, but for the wall times and how the runs got there.
  auto without_bookkeeping = [](std::map<std::string, std::map<std::string, std::string>> rows) {
    for (auto& [name, row] : rows)
      for (const char* c : {"wall_seconds", "state", "resumed_from", "exit_status"}) row.erase(c);
    return rows;
  };
  EXPECT_EQ(without_bookkeeping(read_csv(dir + "/ref/summary.csv")),
            without_bookkeeping(read_csv(dir + "/cut/summary.csv")));
  EXPECT_EQ(read_text(dir + "/ref/strokes.csv"), read_text(dir + "/cut/strokes.csv"));
}

}  // namespace
}  // namespace granmix
