// The child-process pool of `granmix study` (see process_pool.hpp).
#include "study/process_pool.hpp"

#include <driver/stop_signal.hpp>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <map>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace granmix::study {

namespace {

using Clock = std::chrono::steady_clock;

pid_t spawn(const Command& c) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, c.log_file.c_str(),
                                   O_WRONLY | O_CREAT | (c.append_log ? O_APPEND : O_TRUNC), 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  posix_spawnattr_setpgroup(&attr, 0);
  sigset_t none, defaults;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attr, &none);
  // The pool's own SIGINT/SIGTERM handlers must not be inherited as "ignored" by accident.
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  std::vector<char*> argv;
  for (const auto& a : c.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  // A copy without close-on-exec is what the child inherits (the pool spawns from one thread).
  const int shared = c.shared_fd >= 0 ? ::fcntl(c.shared_fd, F_DUPFD, 3) : -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, &attr, argv.data(), environ);
  if (shared >= 0) ::close(shared);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) throw std::runtime_error("cannot start " + c.argv[0] + ": " + std::strerror(rc));
  return pid;
}

int exit_status(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

}  // namespace

std::vector<Outcome> run_pool(const std::vector<Command>& commands, int jobs,
                              const std::function<void(std::size_t)>& on_start,
                              const std::function<void(std::size_t, const Outcome&)>& on_finish) {
  if (jobs < 1) jobs = 1;
  std::vector<Outcome> outcomes(commands.size());
  std::map<pid_t, std::pair<std::size_t, Clock::time_point>> running;
  std::size_t next = 0;
  int forwarded = 0;
  while (next < commands.size() || !running.empty()) {
    const int sig = stop_signal();
    if (sig != 0 && forwarded == 0) {
      for (const auto& [pid, _] : running) ::kill(pid, sig);
      forwarded = sig;
    }
    while (sig == 0 && next < commands.size() && static_cast<int>(running.size()) < jobs) {
      if (on_start) on_start(next);
      running[spawn(commands[next])] = {next, Clock::now()};
      ++next;
    }
    if (running.empty()) break;  // stopped: nothing more will start
    int status = 0;
    // Polled, so that a stop signal is seen while children run (the handlers use SA_RESTART).
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid == 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      continue;
    }
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;  // not one of ours
    const auto [index, started] = it->second;
    running.erase(it);
    outcomes[index].exit_status = exit_status(status);
    outcomes[index].wall_seconds = std::chrono::duration<double>(Clock::now() - started).count();
    if (on_finish) on_finish(index, outcomes[index]);
  }
  return outcomes;
}

Outcome run_one(const Command& command) { return run_pool({command}, 1, nullptr, nullptr).front(); }

}  // namespace granmix::study
