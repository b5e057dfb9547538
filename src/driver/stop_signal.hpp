#pragma once
//! SIGINT / SIGTERM during `granmix run`: the handler only records the signal; the run loop
//! looks at it between time-series rows (and between settling checks), writes a checkpoint,
//! flushes the output and ends with exit code 128 + signal (130 for SIGINT, 143 for SIGTERM;
//! 1 if the checkpoint cannot be written). The handlers are installed once the bed and the
//! engine are ready, so a signal during bed insertion still ends the process at once. They
//! reset themselves on delivery (SA_RESETHAND): a second Ctrl-C while the checkpoint is
//! written ends the process at once (the previous checkpoint is then still intact, see
//! io/checkpoint.hpp). A signal while settling stops without a checkpoint (nothing to resume).
namespace granmix {

//! Installs the handlers for SIGINT and SIGTERM and clears any recorded signal.
void install_stop_handlers();
//! Restores the default action of both signals.
void remove_stop_handlers();
//! The signal received since install_stop_handlers (or request_stop), 0 if none.
int stop_signal();
//! Records sig as if it had been delivered (tests drive the stop path with it); 0 clears.
void request_stop(int sig);

}  // namespace granmix
