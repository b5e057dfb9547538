#pragma once
//! `granmix run`: scene -> bed -> engine -> settling -> main loop -> HDF5 output.
//!
//! The sequence (RunJob::run):
//!  1. resolve_scene: the scene (a file or the built-in paper scene), --set overrides and -o
//!     applied, fully validated before any work.
//!  2. The bed: --initial FILE gives the last snapshot of a granmix file (x, v, w, r, id; mass
//!     and inertia from material.density; no settling), --initial-checkpoint CKPT a
//!     checkpoint's full state with its contact history (initial_state.hpp: re-settling when
//!     the forces at rest differ), else make_initial_bed(scene).
//!  3. The engine configuration from the scene and the bed's extent (make_engine_config).
//!  4. Settling (time.settle > 0, no --initial): bar at rest, until the bed is at rest (see
//!     SettleRule) or time.settle has passed. Then the clock restarts at t = 0 and the bar moves.
//!     A run from a checkpoint (--initial-checkpoint) whose forces at rest differ from the
//!     checkpoint's scene re-settles the same way for at most time.resettle (initial_state.hpp).
//!  5. The main loop: time.duration in chunks of one timeseries interval; a /timeseries row
//!     after each chunk, a snapshot every snapshot interval, both at t = 0 too (the settled bed
//!     is snapshot 000000), and a last snapshot at the end if the duration is not a whole
//!     number of snapshot intervals. A checkpoint (io/checkpoint.hpp) every checkpoint interval
//!     and at the end.
//!  6. At the end, /summary: P_B over analysis.window from the /timeseries rows (see
//!     write_timeseries_summary in run_analysis.hpp).
//! Intervals are rounded to whole steps (Schedule).
//!
//! Stability guard (README.md, "Stability guard and exit codes"): the engine's device checks
//! (overlap, speed, domain, NaN: EngineError) and, at each /timeseries row, the host's
//! energy-jump check (EnergyJumpRule). On a trip the row at the tripped state is not written;
//! the output is flushed up to its last row, the last good state (the engine state at that
//! last row, with its pair history) is written as the checkpoint, so that `--restart` from it
//! works, and the EngineError is rethrown with the checkpoint named in its message. A trip
//! while settling writes no checkpoint (there is no row yet).
//!
//! Time-step check (check_time_step in scene/engine_config.hpp), when the job is built: a
//! warning on the log (stderr without a log), or InputError per time.dt_check.
//!
//! /timeseries columns (timeseries_column_names()): t [s], kinetic_energy, rotational_energy
//! [J], max_overlap_ratio [1], bar_x [m] (the schedule's left face, NaN without a stirrer),
//! bar_position [m] (the left face where the bar stands: the schedule's with the rigid drive),
//! bar_force_x [N] (the x-force the particles exert on the bar at the row's step; 0 without a
//! stirrer), bar_stalled_steps [1] (steps since the previous row in which the force-limited
//! drive stood still; 0 with the rigid drive), then the analysis of the
//! state at that row (analysis::state_columns(), SI units): Pi, Pi_x, Pi_y, Pi_z [m/s],
//! Y_small, Y_large, Y_all [1], H_PB [m] (NaN when the scene's gravity points up its axis, for
//! which the analysis has no floor).
//!
//! Restart (RunOptions::restart_file, `granmix run --restart CKPT`): the scene is the one in
//! the checkpoint; only time.duration (the total simulated time to reach, counted from t = 0
//! after settling) and output.checkpoint_interval may be overridden. When time.duration is
//! overridden and analysis.window was the default [0, old duration], the window follows it
//! to [0, new duration]. The engine resumes bit for bit (StartMode::resume, the pair history,
//! the clock, the bar's flag and drive, the same EngineConfig from the recorded bed extent). Without
//! -o the output beside the checkpoint (its recorded name, in the checkpoint's folder) is
//! continued: rows and snapshots written after the checkpoint by an interrupted run are cut
//! off first (truncate_output_for_restart) and written again, so none is duplicated. With -o
//! naming another file, a new file starts at the checkpoint: its first row and snapshot
//! 000000 are the checkpoint's state at t = step * dt.
#include <granmix/simulation.hpp>

#include <analysis/state.hpp>
#include <driver/initial_state.hpp>
#include <driver/progress.hpp>
#include <io/output_file.hpp>
#include <scene/engine_config.hpp>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace granmix {

struct RunOptions {
  std::string scene_file;              //!< empty: the built-in paper scene
  std::vector<std::string> overrides;  //!< --set table.key=value, in order
  std::string initial_file;            //!< --initial: start from this file's last snapshot
  std::string initial_checkpoint;      //!< --initial-checkpoint: start from this checkpoint's state (initial_state.hpp)
  std::string output_file;             //!< -o: replaces output.file when non-empty
  std::string backend;                 //!< "serial", "openmp"; empty: default_backend()
  int threads = 0;                     //!< --threads; 0: Kokkos's default
  bool settle_only = false;            //!< settle, write t = 0, stop (time.duration unused)
  bool quiet = false;                  //!< no progress lines
  std::string restart_file;            //!< --restart: continue the run of this checkpoint
};

//! Step 1. Throws InputError (bad scene, bad override, unreadable file, empty -o; with
//! restart_file: unreadable checkpoint, an override other than time.duration and
//! output.checkpoint_interval, a scene file or --initial or --settle-only given too).
Scene resolve_scene(const RunOptions& options);

//! The output a restart continues when -o is not given: the checkpoint's recorded output name
//! in the checkpoint's folder.
std::string restart_output_path(const std::string& checkpoint, const std::string& recorded_output);

//! Intervals in whole steps of dt: steps_per_row = max(1, round(timeseries_interval / dt));
//! steps_per_snapshot = the multiple of steps_per_row nearest to snapshot_interval / dt (at
//! least one), so that every snapshot coincides with a row; total_steps = round(duration / dt)
//! (at least 1), 0 for settle_only; settle_steps = round(settle / dt), 0 when not settling;
//! steps_per_checkpoint: like steps_per_snapshot, the multiple of steps_per_row nearest to
//! checkpoint_interval / dt (at least one row). Throws InputError when a count of steps, rows
//! or snapshots would exceed 2^53 (an absurd duration or interval for the dt).
struct Schedule {
  double dt = 0;
  std::int64_t steps_per_row = 1, steps_per_snapshot = 1, total_steps = 0, settle_steps = 0;
  std::int64_t steps_per_checkpoint = 1;
};
Schedule make_schedule(const Scene& scene, double dt, bool settle, bool settle_only);

//! When settling stops early: the bed's kinetic energy (translational + rotational) is below
//! energy_fraction * M |g| r_max at two checks in a row, check_interval apart. M |g| r_max is
//! the potential energy of lifting the whole bed by one largest radius, so the threshold scales
//! with the bed; 1e-6 of it means an rms speed of sqrt(2e-6 |g| r_max), 0.55 mm/s for the paper's
//! particles, well below any stirring speed. Without gravity the threshold is 0: settling runs
//! its full time.
struct SettleRule {
  double energy_fraction = 1e-6;
  double check_interval = 0.01;  //!< [s]
};

//! The host-side whole-bed check, at every /timeseries row: the bed's kinetic energy
//! (translational + rotational) E_k trips the guard (kErrorEnergyJump) when
//!   E_k > energy_jump * max(E_k at the previous row, floor),
//! floor = M |g| r_max (the potential energy of lifting the whole bed by one largest radius,
//! i.e. an rms speed of sqrt(2 |g| r_max), 0.55 m/s for the paper's particles: far above any
//! stirred-bed motion, so waking from rest never trips), or 0.5 M (1 m/s)^2 without gravity
//! (the characteristic speed's lower bound). energy_jump = guard.energy_jump; 0 = off.
struct EnergyJumpRule {
  double energy_jump = 0;
  double floor = 0;  //!< [J]
  //! True when `now` is a jump over `before`.
  bool tripped(double before, double now) const {
    return energy_jump > 0 && !(now <= energy_jump * std::max(before, floor));
  }
};

struct SettleResult {
  std::int64_t steps = 0;
  double time = 0;          //!< settling time used [s]
  double energy = 0;        //!< kinetic + rotational energy at the end [J]
  double threshold = 0;     //!< the rest threshold [J]
  bool at_rest = false;     //!< stopped by the rule (false: ran the full settle time, or no settling)
};

struct RunSummary {
  std::string output;
  std::string checkpoint;         //!< the last checkpoint written ("" if none)
  int signal = 0;                 //!< SIGINT/SIGTERM that stopped the run early (0: ran to the end)
  bool interrupted_settling = false;  //!< the signal came while settling: no checkpoint
  std::int64_t start_step = 0;    //!< step the main loop started from (a restart's checkpoint)
  bool has_p_b = false;           //!< /summary written
  double p_b = 0;                 //!< its P_B [m/s]
  int particles = 0;
  std::int64_t settle_steps = 0, steps = 0;
  double t_end = 0;
  std::size_t rows = 0, snapshots = 0;
  double wall_seconds = 0;      //!< from RunJob's construction to finish()
  double stepping_seconds = 0;  //!< inside Simulation::advance
};
//! Wall time, steps, particle-steps per second, the output and how to look at it.
void print_summary(std::ostream& out, const RunSummary& s);

//! The /timeseries columns, in order (the five run columns, then analysis::state_columns()).
const std::vector<std::string>& timeseries_column_names();

//! One run on ExecSpace (Kokkos::Serial or Kokkos::OpenMP); Kokkos must be initialized.
//! run() does it all, and stops early (interrupt) when stop_signal() is set, which it checks
//! between rows and between settling checks; start() / step() / finish() let a test watch the
//! run between rows.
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
  void step();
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
  std::string write_checkpoint_of(const HostParticles& particles, const PairHistory& history,
                                  std::int64_t step, bool bar_moving, const BarDrive& drive);
  void write_row(const HostParticles& host, const Snapshot& snap);
  void write_snapshot(const Snapshot& snap);
  //! The bar where it stands now, as snapshots and the bar_position column record it (none
  //! without a bar): Simulation::bar(), the schedule's with the rigid drive.
  std::optional<AlignedBox> bar_position() const;
  //! The snapshot of a host copy of the current state, with the domain box and bar_position().
  Snapshot snapshot_of(const HostParticles& host) const;
  void start_restart();
  RunSummary summary_so_far();

  //! What a restart takes from its checkpoint besides the engine state.
  struct RestartPoint {
    std::string checkpoint;
    std::int64_t step = 0, next_row = 0, next_snapshot = 0, last_snapshot_step = -1;
    bool append = true;  //!< continue the checkpoint's own output (false: a new file, -o)
    std::vector<std::string> row_columns;
    std::vector<double> last_row;  //!< the row at the checkpoint, to recognise its output
  };

  Scene scene_;
  RunOptions options_;
  std::ostream* log_;
  bool terminal_;
  std::chrono::steady_clock::time_point started_;
  std::unique_ptr<Simulation<ExecSpace>> sim_;
  BedExtent extent_;  //!< what the EngineConfig was made from (checkpointed)
  std::optional<analysis::AnalysisParams> analysis_;  //!< none: the analysis columns are NaN
  std::optional<RestartPoint> restart_;
  std::optional<PairHistory> initial_history_;  //!< --initial-checkpoint: its pair history (until imported)
  std::vector<std::string> resettle_keys_;      //!< --initial-checkpoint: why the run re-settles (none: it does not)
  std::string checkpoint_path_, last_checkpoint_;
  std::vector<double> last_row_;  //!< the last /timeseries row written (the checkpoint's fingerprint)
  bool settle_interrupted_ = false;
  Schedule schedule_;
  SettleRule rule_;
  EnergyJumpRule energy_rule_;
  double row_energy_ = 0;  //!< E_k at the last row written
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
