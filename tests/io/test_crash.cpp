//! kill -9 of a writer process: the file stays readable up to the last flush, and append
//! continues it.
#include "io_test_support.hpp"
#include "test_main.hpp"

#include <io/reader.hpp>

#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <cstring>

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

namespace granmix::iotest {
namespace {

//! The shared main's first hook: `--crash-child PATH FD` runs the writer instead of the tests
//! (a fresh process, started by fork + exec so that no OpenMP or HDF5 state is shared with
//! the parent).
int crash_child_hook(int argc, char** argv) {
  if (argc == 4 && std::strcmp(argv[1], "--crash-child") == 0) {
    Kokkos::initialize();
    return crash_child_main(argv[2], std::atoi(argv[3]));
  }
  return -1;
}
[[maybe_unused]] const bool hooked = test::set_main_hooks({crash_child_hook, nullptr});

//! Starts `this_executable --crash-child path fd` and waits (60 s at most) until it reports ready.
pid_t start_crash_child(const std::string& path, bool* ready) {
  int fds[2];
  if (::pipe(fds) != 0) return -1;
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    const std::string fd = std::to_string(fds[1]);
    ::execl("/proc/self/exe", "granmix_io_tests", "--crash-child", path.c_str(), fd.c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(fds[1]);
  pollfd p{fds[0], POLLIN, 0};
  char byte = 0;
  *ready = pid > 0 && ::poll(&p, 1, 60000) == 1 && ::read(fds[0], &byte, 1) == 1 && byte == 'R';
  ::close(fds[0]);
  return pid;
}

TEST(Crash, KilledWriterLeavesFileReadableUpToLastFlush) {
  ScratchDir dir;
  const std::string path = dir.file("crash.h5");
  bool ready = false;
  const pid_t pid = start_crash_child(path, &ready);
  ASSERT_GT(pid, 0);
  ::kill(pid, SIGKILL);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(ready) << "the child did not reach its kill point (exit status " << status << ")";
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);

  // Three snapshots; 13 rows (9 flushed with the snapshots, 4 by a full block); the 14th was
  // only in the child's memory.
  ASSERT_EQ(count_snapshots(path), 3u);
  for (int s = 0; s < 3; ++s) {
    const Snapshot snap = read_snapshot(path, static_cast<std::size_t>(s));
    const Snapshot expected = make_snapshot(synthetic_time(s), synthetic_store(20, s));
    EXPECT_EQ(snap.t, expected.t);
    EXPECT_EQ(snap.id, expected.id);
    EXPECT_EQ(snap.x, expected.x);
  }
  for (const std::string& column : kColumns) ASSERT_EQ(read_timeseries(path, column).size(), 13u) << column;
  EXPECT_EQ(read_timeseries(path, "bar_x").back(), -12.0);

  if (h5py_or_ci_failure()) {
    std::string messages;
    EXPECT_EQ(run_h5py_check(path, 3, 20, 13, true, &messages), 0) << messages;
  }

  OutputFile out = OutputFile::append(path);
  EXPECT_EQ(out.snapshot_count(), 3u);
  EXPECT_EQ(out.row_count(), 13u);
  out.append_row(synthetic_row(13));
  out.write_snapshot(synthetic_time(3), synthetic_store(20, 3));
  out.close();
  EXPECT_EQ(count_snapshots(path), 4u);
  EXPECT_EQ(read_last_snapshot(path).t, synthetic_time(3));
  if (h5py_or_ci_failure()) {
    std::string messages;
    EXPECT_EQ(run_h5py_check(path, 4, 20, 14, true, &messages), 0) << messages;
  }
}

}  // namespace
}  // namespace granmix::iotest
