// Determinism of the granmix binary itself: the whole output files of a short run (the output,
// its checkpoint and its XDMF sidecar), compared object by object and byte by byte
// (tests/app/same_file.py, h5py) between --threads 1 and --threads 2 and between --backend
// serial and --backend openmp. The only attributes left out are the two that name the
// configuration (/threads, /backend). Each run writes run.h5 in a folder of its own, so the
// file names recorded in the files are the same.
//
// A Serial-only build (Debian's Kokkos package) cannot change threads or backend; there the
// run is compared with the same run under another neighbor-list rebuild schedule
// (integrator.skin 1 mm and 4 mm: rebuilt at other steps, so also the storage order, sorted by
// cell at each rebuild, differs between the two), leaving out the resolved scene text that
// records the skin (that test runs in every build). Without h5py these tests skip, except
// under CI=true, where they fail.
#include "app_test_support.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace granmix::apptest {
namespace {

namespace fs = std::filesystem;

bool have_h5py() { return std::system("/usr/bin/python3 -c 'import h5py, numpy' >/dev/null 2>&1") == 0; }

//! Skips without h5py, but fails under CI=true.
#define REQUIRE_H5PY()                                                                                  \
  do {                                                                                                  \
    if (!have_h5py()) {                                                                                 \
      const char* ci = std::getenv("CI");                                                               \
      if (ci != nullptr && std::string(ci) == "true") FAIL() << "CI=true: /usr/bin/python3 lacks h5py"; \
      GTEST_SKIP() << "no /usr/bin/python3 with h5py";                                                  \
    }                                                                                                   \
  } while (0)

//! The small paper-scene run (200 particles, settled 0.02 s, 0.05 s, snapshots every 0.02 s,
//! a checkpoint at 0.03 s) in dir/name/run.h5, with `extra` options.
void run_into(const std::string& dir, const std::string& name, const std::vector<std::string>& extra) {
  const std::string d = dir + "/" + name;
  fs::create_directories(d);
  std::vector<std::string> args{"run",
                                "--set",
                                "particles.count=200",
                                "--set",
                                "time.settle=0.02",
                                "--set",
                                "time.duration=0.05",
                                "--set",
                                "output.snapshot_interval=0.02",
                                "--set",
                                "output.checkpoint_interval=0.03",
                                "-q",
                                "-o",
                                "run.h5"};
  args.insert(args.end(), extra.begin(), extra.end());
  const Result r = run_granmix(args, d);
  ASSERT_EQ(r.rc, 0) << name << ": " << r.err;
}

//! same_file.py on dir/a/file and dir/b/file; returns its exit status, prints its report.
int same_file(const std::string& dir, const std::string& a, const std::string& b, const std::string& file,
              const std::vector<std::string>& ignore) {
  std::string cmd = "/usr/bin/python3 '" GRANMIX_SAME_FILE_SCRIPT "' '" + dir + "/" + a + "/" + file + "' '" + dir +
                    "/" + b + "/" + file + "'";
  for (const std::string& i : ignore) cmd += " --ignore '" + i + "'";
  cmd += " > '" + dir + "/compare.txt' 2>&1";
  const int status = std::system(cmd.c_str());
  std::printf("  %s vs %s, %s: %s", a.c_str(), b.c_str(), file.c_str(), read_text(dir + "/compare.txt").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

//! The three files of run a and run b are the same, but for the attributes in `ignore`.
void expect_same_run(const std::string& dir, const std::string& a, const std::string& b,
                     const std::vector<std::string>& ignore) {
  for (const std::string f : {"run.h5", "run.checkpoint.h5"})
    EXPECT_EQ(same_file(dir, a, b, f, ignore), 0) << a << " and " << b << " differ in " << f << ":\n"
                                                  << read_text(dir + "/compare.txt");
  const std::string xa = read_text(dir + "/" + a + "/run.xdmf"), xb = read_text(dir + "/" + b + "/run.xdmf");
  EXPECT_FALSE(xa.empty()) << "no XDMF sidecar";
  EXPECT_EQ(xa, xb) << "the XDMF sidecars differ";
}

const std::vector<std::string> kConfigAttributes{"/@threads", "/@backend"};

TEST(CliDeterminism, OneAndTwoThreadsWriteTheSameFiles) {
  if (!granmix_has_openmp())
    GTEST_SKIP() << "a Serial-only build: see CliDeterminism.RebuildScheduleWritesTheSameFiles";
  REQUIRE_H5PY();
  const std::string dir = scratch_dir();
  run_into(dir, "openmp1", {"--backend", "openmp", "--threads", "1"});
  run_into(dir, "openmp2", {"--backend", "openmp", "--threads", "2"});
  expect_same_run(dir, "openmp1", "openmp2", kConfigAttributes);
}

TEST(CliDeterminism, SerialAndOpenMPBackendsWriteTheSameFiles) {
  if (!granmix_has_openmp())
    GTEST_SKIP() << "a Serial-only build: see CliDeterminism.RebuildScheduleWritesTheSameFiles";
  REQUIRE_H5PY();
  const std::string dir = scratch_dir();
  run_into(dir, "serial", {"--backend", "serial"});
  run_into(dir, "openmp2", {"--backend", "openmp", "--threads", "2"});
  expect_same_run(dir, "serial", "openmp2", kConfigAttributes);
}

// In every build (the only determinism check at the CLI level in a Serial-only one): another
// rebuild schedule gives the same output file and sidecar, but for the scene text that records
// the skin. The checkpoints hold the particles in storage order, which the schedule changes
// (they differ, and must), so they are compared by what they do: both restart to t = 0.07 s,
// and the continued outputs are again the same.
TEST(CliDeterminism, RebuildScheduleWritesTheSameFiles) {
  REQUIRE_H5PY();
  const std::string dir = scratch_dir();
  run_into(dir, "skin1mm", {"--backend", "serial", "--set", "integrator.skin=0.001"});
  run_into(dir, "skin4mm", {"--backend", "serial", "--set", "integrator.skin=0.004"});
  std::vector<std::string> ignore = kConfigAttributes;
  ignore.push_back("/@scene");
  EXPECT_EQ(same_file(dir, "skin1mm", "skin4mm", "run.h5", ignore), 0) << read_text(dir + "/compare.txt");
  EXPECT_EQ(read_text(dir + "/skin1mm/run.xdmf"), read_text(dir + "/skin4mm/run.xdmf"));
  EXPECT_NE(same_file(dir, "skin1mm", "skin4mm", "run.checkpoint.h5", ignore), 0)
      << "the same storage order under both schedules: the case compares nothing that differs";
  for (const std::string run : {"skin1mm", "skin4mm"}) {
    const Result r = run_granmix(
        {"run", "--restart", "run.checkpoint.h5", "--set", "time.duration=0.07", "--backend", "serial", "-q"},
        dir + "/" + run);
    ASSERT_EQ(r.rc, 0) << run << ": " << r.err;
  }
  EXPECT_EQ(same_file(dir, "skin1mm", "skin4mm", "run.h5", ignore), 0) << read_text(dir + "/compare.txt");
}

}  // namespace
}  // namespace granmix::apptest
