#pragma once
//! Starting the granmix binary from a test: posix_spawn, not fork + exec. glibc's posix_spawn
//! clones without copying the parent's page tables; fork copies them, and under
//! AddressSanitizer (whose shadow maps the whole address space) that was most of a spawned
//! case's cost: the instrumented fuzz test spent 136 s of system time on its 1271 children,
//! 110 ms each, against 50 ms for the child alone.
#include <spawn.h>
#include <sys/types.h>
#include <unistd.h>  // environ (a GNU extension there; g++ defines _GNU_SOURCE)

#include <string>
#include <vector>

namespace granmix::testspawn {

//! Starts args[0] (a path) with args in the folder cwd, its stdout and stderr on out_fd and
//! err_fd (the caller closes its copies). Returns the child's pid, or -1 when it could not be
//! started (no such program, no such folder).
inline pid_t spawn_child(const std::vector<std::string>& args, const std::string& cwd, int out_fd, int err_fd) {
  std::vector<std::string> text = args;
  std::vector<char*> argv;
  for (std::string& a : text) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  if (posix_spawn_file_actions_init(&actions) != 0) return -1;
  pid_t pid = -1;
  if (posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str()) == 0 &&
      posix_spawn_file_actions_adddup2(&actions, out_fd, 1) == 0 &&
      posix_spawn_file_actions_adddup2(&actions, err_fd, 2) == 0 &&
      posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) != 0)
    pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

}  // namespace granmix::testspawn
