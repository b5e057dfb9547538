#pragma once
//! `granmix run`: scene -> bed -> engine -> settling -> main loop -> HDF5 output.
//!
//! The sequence (RunJob::run):
//!  1. resolve_scene: the scene (a file or the built-in paper scene), --set overrides and -o
//!     applied, fully validated before any work.
//!  2. The bed: --initial FILE gives the last snapshot of a granmix file (x, v, w, r, id; mass
//!     and inertia from material.density; no settling), --initial-checkpoint CKPT a
//!     checkpoint's full state with its contact history (scene/initial_state.hpp: re-settling when
//!     the forces at rest differ), else make_initial_bed(scene).
//!  3. The engine configuration from the scene and the bed's extent (make_engine_config).
//!  4. Settling (time.settle > 0, no --initial): bar at rest, until the bed is at rest (see
//!     SettleRule) or time.settle has passed. Then the clock restarts at t = 0 and the bar moves.
//!     A run from a checkpoint (--initial-checkpoint) whose forces at rest differ from the
//!     checkpoint's scene re-settles the same way for at most time.resettle (scene/initial_state.hpp).
//!  5. The main loop: time.duration in chunks of one timeseries interval; a /timeseries row
//!     after each chunk, a snapshot every snapshot interval, both at t = 0 too (the settled bed
//!     is snapshot 000000), and a last snapshot at the end if the duration is not a whole
//!     number of snapshot intervals. A checkpoint (io/checkpoint.hpp) every checkpoint interval
//!     and at the end.
//!  6. At the end, /summary: P_B over analysis.window from the /timeseries rows (see
//!     write_timeseries_summary in run_analysis.hpp).
//! Intervals are rounded to whole steps (schedule.hpp).
//!
//! Stability guard (README.md, "Stability guard and exit codes"): the engine's device checks
//! (overlap, speed, domain, NaN: EngineError, include/granmix/guard.hpp) and, at each
//! /timeseries row, the host's energy-jump check (energy_jump.hpp). On a trip the row at the tripped state is not
//! written; the output is flushed up to its last row, the last good state (the engine state at that last row, with its
//! pair history) is written as the checkpoint, so that `--restart` from it works, and the EngineError is rethrown with
//! the checkpoint named in its message. A trip while settling writes no checkpoint (there is no row yet).
//!
//! Time-step check (check_time_step in scene/engine_config.hpp), when the job is built: a
//! warning on the log (stderr without a log), or InputError per time.dt_check.
//!
//! /timeseries columns: timeseries_row.hpp. Restart (`granmix run --restart CKPT`): restart.hpp.
#include <granmix/simulation.hpp>

#include <analysis/state.hpp>
#include <driver/energy_jump.hpp>
#include <driver/progress.hpp>
#include <driver/restart.hpp>
#include <driver/run_options.hpp>
#include <driver/run_summary.hpp>
#include <driver/schedule.hpp>
#include <driver/settle_rule.hpp>
#include <driver/timeseries_row.hpp>
#include <io/output_file.hpp>
#include <scene/engine_config.hpp>

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace granmix {

//! One run on ExecSpace (Kokkos::Serial or Kokkos::OpenMP); Kokkos must be initialized.
//! run() does it all, and stops early (interrupt) when stop_signal() is set, which it checks
//! between rows and between settling checks; start() / advance_row() / finish() let a test
//! watch the run between rows.
template <class ExecSpace>
class RunJob {
 public:
  //! Steps 2 and 3: the bed and the engine (with options.restart_file: the checkpoint's
  //! state; InputError when it cannot be read or does not fit the scene). log: progress and
  //! notes (nullptr: silent); terminal: redraw progress in place.
  RunJob(Scene scene, const RunOptions& options, std::ostream* log = nullptr, bool terminal = false);
  ~RunJob();

  RunSummary run();
  //! After start(): the remaining rows, then finish() (or interrupt() on a stop signal).
  RunSummary run_remaining();

  //! Creates the output, settles, writes the t = 0 row and snapshot 000000.
  void start();
  bool done() const;
  //! Advances one row's worth of steps (fewer at the end), writes the row, a due snapshot and
  //! a due checkpoint.
  void advance_row();
  //! Last snapshot if due, the end checkpoint, closes the output, writes /summary.
  RunSummary finish();
  //! Stops early (after start()): writes a checkpoint of the current state (unless still
  //! settling), flushes and closes the output. signal goes to RunSummary::signal.
  RunSummary interrupt(int signal);
  //! Writes the checkpoint of the current state now (flushing the output first); returns its path.
  std::string write_checkpoint();

  const Scene& scene() const { return scene_; }
  const Schedule& schedule() const { return schedule_; }
  const SettleResult& settle_result() const { return settled_; }
  //! --initial-checkpoint: the keys that made this run re-settle (empty: none, or not from a checkpoint).
  const std::vector<std::string>& resettle_keys() const { return resettle_keys_; }
  const EnergyJumpRule& energy_rule() const { return energy_rule_; }
  Simulation<ExecSpace>& simulation() { return *sim_; }
  //! Snapshots written so far (the index of the next one).
  std::size_t snapshots_written() const { return snapshots_; }
  //! The checkpoint this job writes (`<output stem>.checkpoint.h5`).
  const std::string& checkpoint_file() const { return checkpoint_path_; }
  bool restarted() const { return restart_.has_value(); }

 private:
  void settle();
  void advance(std::int64_t n);
  //! Saves the engine state of the row just written: what a trip checkpoints.
  void keep_good_state(const HostParticles& host);
  //! A trip: flush, checkpoint the last good state (not while settling), rethrow with it named.
  [[noreturn]] void tripped(const EngineError& e);
  //! The energy-jump rule on the state of the row about to be written (tripped() if it fails).
  void check_energy_jump(const HostParticles& host);
  std::string write_checkpoint_of(const HostParticles& particles, const PairHistory& history, std::int64_t step,
                                  bool bar_moving, const BarDrive& drive);
  void write_row(const HostParticles& host, const Snapshot& snap);
  void write_snapshot(const Snapshot& snap);
  //! The bar where it stands now, as snapshots and the bar_position column record it (none
  //! without a bar): Simulation::bar(), the schedule's with the rigid drive.
  std::optional<AlignedBox> bar_position() const;
  //! The snapshot of a host copy of the current state, with the domain box and bar_position().
  Snapshot snapshot_of(const HostParticles& host) const;
  void start_restart();
  //! An output of an older granmix continued by a restart lacks the columns added since (the
  //! list only grows at its end): they join it, NaN in its earlier rows.
  void add_newer_columns();
  //! The engine and schedule of a restart (restart.hpp).
  void build_from_restart();
  //! The engine and schedule of a new run, on the bed of --initial, --initial-checkpoint or the scene.
  void build_from_bed();
  //! A new output file at path with this run's root attributes.
  void create_output(const std::string& path);
  RunSummary summary_so_far();

  Scene scene_;
  RunOptions options_;
  std::ostream* log_;
  bool terminal_;
  std::chrono::steady_clock::time_point started_;
  std::unique_ptr<Simulation<ExecSpace>> sim_;
  BedExtent extent_;                                  //!< what the EngineConfig was made from (checkpointed)
  std::optional<analysis::AnalysisParams> analysis_;  //!< none: the analysis columns are NaN
  //! The positions at t = 0, Doucet_position's reference (position_reference.hpp); none: NaN.
  std::optional<analysis::PositionReference> reference_;
  std::optional<RestartPoint> restart_;
  std::vector<std::string> resettle_keys_;  //!< --initial-checkpoint: why the run re-settles (none: it does not)
  std::string checkpoint_path_, last_checkpoint_;
  std::vector<double> last_row_;  //!< the last /timeseries row written (the checkpoint's fingerprint)
  bool settle_interrupted_ = false;
  Schedule schedule_;
  SettleRule rule_;
  EnergyJumpRule energy_rule_;
  double row_energy_ = 0;       //!< E_k at the last row written
  bool overlap_noted_ = false;  //!< the note on a large overlap was printed (once per run)
  bool settling_ = false;
  //! The engine state at the last row written (a trip's checkpoint).
  struct GoodState {
    HostParticles particles;
    PairHistory history;
    std::int64_t step = -1;
    bool bar_moving = false;
    BarDrive drive;
  } good_;
  std::int64_t row_stalled_steps_ = 0;  //!< the drive's stalled-step count at the last row written
  SettleResult settled_;
  std::unique_ptr<OutputFile> out_;
  std::unique_ptr<Progress> progress_;
  std::int64_t last_snapshot_step_ = -1;
  std::size_t snapshots_ = 0;
  double stepping_seconds_ = 0;
};

//! The whole of `granmix run`: resolve the scene, start Kokkos on the chosen backend, run,
//! print the summary on stdout and progress on stderr. SIGINT/SIGTERM stop it between rows
//! (stop_signal.hpp): a checkpoint is written and 128 + signal returned (130, 143). Returns 0
//! at the end of the run; throws InputError (bad input), IoError (output, checkpoint),
//! EngineError (a guard trip; the CLI exits with 3) or std::exception otherwise.
int run_job(const RunOptions& options);

}  // namespace granmix
