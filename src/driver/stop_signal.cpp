// The stop flag of `granmix run` (see stop_signal.hpp).
#include "driver/stop_signal.hpp"

#include <csignal>
#include <initializer_list>

namespace granmix {

namespace {

volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_stop_signal(int sig) { g_signal = sig; }

void set_action(int sig, void (*handler)(int), int flags) {
  struct sigaction action {};
  action.sa_handler = handler;
  sigemptyset(&action.sa_mask);
  action.sa_flags = flags;
  sigaction(sig, &action, nullptr);
}

}  // namespace

void install_stop_handlers() {
  g_signal = 0;
  for (int sig : {SIGINT, SIGTERM}) set_action(sig, on_stop_signal, SA_RESETHAND | SA_RESTART);
}

void remove_stop_handlers() {
  for (int sig : {SIGINT, SIGTERM}) set_action(sig, SIG_DFL, 0);
}

int stop_signal() { return g_signal; }

void request_stop(int sig) { g_signal = sig; }

}  // namespace granmix
