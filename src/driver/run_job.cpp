// The run sequence of `granmix run` (see run_job.hpp).
#include "driver/run_job.hpp"

#include "driver/backend.hpp"
#include "driver/dispatch_backend.hpp"
#include "driver/observables.hpp"
#include "driver/position_reference.hpp"
#include "driver/run_analysis.hpp"
#include "driver/stop_signal.hpp"

#include <io/checkpoint.hpp>
#include <io/output_truncation.hpp>
#include <scene/bed_check.hpp>
#include <scene/ensemble_perturbation.hpp>
#include <scene/initial_state.hpp>
#include <scene/input_error.hpp>

#include <unistd.h>

#include <csignal>
#include <cstring>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <sstream>

namespace granmix {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

//! time.dt_check applied to check_time_step's verdict: InputError (exit 2) naming time.dt (or
//! time.dt_safety), a warning on log (stderr without one), or nothing.
void apply_time_step_check(const Scene& s, const BedExtent& bed, double dt, std::ostream* log) {
  if (s.time.dt_check == DtCheck::off) return;
  const TimeStepCheck c = check_time_step(s, bed, dt);
  if (c.verdict == TimeStepCheck::ok) return;
  if (c.verdict == TimeStepCheck::refuse && s.time.dt_check == DtCheck::refuse)
    throw InputError(c.key, "scene error: " + c.message);
  (log ? *log : std::cerr) << "warning: " << c.message << "\n";
}

const char* signal_name(int sig) { return sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "a signal"; }

//! A row's largest overlap ratio above this is noted once in the log.
constexpr double kLargeOverlapNote = 0.5;

}  // namespace

template <class ExecSpace>
RunJob<ExecSpace>::RunJob(Scene scene, const RunOptions& options, std::ostream* log, bool terminal)
    : scene_(std::move(scene)),
      options_(options),
      log_(log),
      terminal_(terminal),
      started_(std::chrono::steady_clock::now()) {
  if (options_.restart_file.empty() && scene_.time.duration == 0) options_.settle_only = true;
  checkpoint_path_ = checkpoint_path(scene_.output.file);
  if (!options_.restart_file.empty())
    build_from_restart();
  else
    build_from_bed();
  note_rounding(log_, "output.checkpoint_interval", scene_.output.checkpoint_interval, schedule_.steps_per_checkpoint,
                schedule_.dt);
  const auto host = sim_->host_state();
  energy_rule_ = make_energy_jump_rule(scene_, bed_energies(host).mass, extent_.rmax);
  analysis_ = row_analysis_params(scene_, host, log_);
}

template <class ExecSpace>
void RunJob<ExecSpace>::build_from_restart() {
  Restart r = read_restart(scene_, options_);
  const Checkpoint& c = r.checkpoint;
  extent_ = c.extent;
  schedule_ = r.schedule;
  restart_ = r.point;
  settled_.steps = c.settle_steps;
  settled_.time = c.settle_time;
  settled_.energy = c.settle_energy;
  settled_.threshold = c.settle_threshold;
  settled_.at_rest = c.settle_at_rest;
  apply_time_step_check(scene_, extent_, r.config.dt, log_);
  sim_ = std::make_unique<Simulation<ExecSpace>>(r.config, c.particles, StartMode::resume);
  sim_->import_history(c.history);
  sim_->reset_clock(c.step);
  sim_->set_bar_moving(c.bar_moving);
  sim_->set_bar_drive(c.bar_drive);
  row_stalled_steps_ = c.bar_drive.stalled_steps;
  if (scene_.analysis.doucet) {
    std::string why;
    reference_ = restart_position_reference(c, restart_output_path(options_.restart_file, c.output), &why);
    if (!reference_ && log_)
      *log_ << "note: --restart: the checkpoint holds no t = 0 positions, and " << why
            << ": Doucet_position holds NaN from here on\n";
  }
  if (log_)
    *log_ << "note: --restart: continuing from " << options_.restart_file << " at t = " << c.time() << " s (step "
          << c.step << ") to t = " << static_cast<double>(schedule_.total_steps) * schedule_.dt << " s\n";
}

template <class ExecSpace>
void RunJob<ExecSpace>::build_from_bed() {
  const bool from_checkpoint = !options_.initial_checkpoint.empty();
  const bool from_file = !options_.initial_file.empty() || from_checkpoint;
  PreparedBed bed;
  std::optional<PairHistory> initial_history;  // --initial-checkpoint: its pair history, until imported
  if (from_file) {
    const std::string& initial_path = from_checkpoint ? options_.initial_checkpoint : options_.initial_file;
    const char* option = from_checkpoint ? "--initial-checkpoint" : "--initial";
    if (same_file(initial_path, scene_.output.file))
      throw InputError("-o",
                       "the output " + scene_.output.file + " is the " + option + " file; it would be overwritten");
    if (from_checkpoint) {
      InitialState initial = read_initial_checkpoint(initial_path, scene_);
      bed.particles = std::move(initial.particles);
      // The bed's own extent: with the bed's forces the engine is the one the bed settled in.
      bed.extent = *initial.extent;
      initial_history = std::move(initial.history);
      resettle_keys_ = granmix::resettle_keys(*initial.scene, scene_);
    } else {
      bed.particles = read_initial_bed(initial_path, scene_);
      bed.extent = measure_bed(scene_, bed.particles);
    }
    check_domain_scale(scene_, bed.extent.rmax);
    if (log_ && !options_.settle_only) {
      *log_ << "note: " << option << ": starting from " << initial_path
            << (from_checkpoint ? " with its contact history" : " (its last snapshot, no contact history)")
            << " (time.settle ignored)";
      if (!resettle_keys_.empty()) {
        *log_ << "; re-settling for at most time.resettle = " << scene_.time.resettle << " s first, as";
        for (const std::string& k : resettle_keys_) *log_ << " " << k;
        *log_ << " differ" << (resettle_keys_.size() == 1 ? "s" : "") << " from the checkpoint's scene";
      }
      *log_ << "\n";
    }
  } else {
    bed = make_initial_bed(scene_);
  }
  check_bed_masses(bed.particles, scene_);
  perturb_velocities(bed.particles, scene_.ensemble);
  if (log_ && scene_.ensemble.velocity_perturbation > 0)
    *log_ << "note: ensemble member " << scene_.ensemble.member << ": initial velocities perturbed by up to "
          << scene_.ensemble.velocity_perturbation << " m/s per component\n";
  extent_ = bed.extent;
  const EngineConfig config = make_engine_config(scene_, bed);
  schedule_ = make_schedule(scene_, config.dt, !from_file, options_.settle_only);
  if (!resettle_keys_.empty() && scene_.time.resettle > 0 && !options_.settle_only)
    schedule_.settle_steps = whole_steps(scene_.time.resettle, config.dt, "time.resettle");
  note_rounding(log_, "output.timeseries_interval", scene_.output.timeseries_interval, schedule_.steps_per_row,
                config.dt);
  note_rounding(log_, "output.snapshot_interval", scene_.output.snapshot_interval, schedule_.steps_per_snapshot,
                config.dt);
  if (!options_.settle_only)
    note_rounding(log_, "time.duration", scene_.time.duration, schedule_.total_steps, config.dt);
  apply_time_step_check(scene_, extent_, config.dt, log_);
  sim_ = std::make_unique<Simulation<ExecSpace>>(config, bed.particles,
                                                 initial_history ? StartMode::resume : StartMode::fresh);
  if (initial_history) sim_->import_history(*initial_history);
}

template <class ExecSpace>
RunJob<ExecSpace>::~RunJob() = default;

template <class ExecSpace>
void RunJob<ExecSpace>::advance(std::int64_t n) {
  const auto t0 = std::chrono::steady_clock::now();
  try {
    sim_->advance(n);
  } catch (const EngineError& e) {
    tripped(e);
  }
  stepping_seconds_ += seconds_since(t0);
}

template <class ExecSpace>
void RunJob<ExecSpace>::keep_good_state(const HostParticles& host) {
  // host is a fresh copy made for this row; keeping it costs nothing but its memory. The
  // history export is one copy of the neighbor list per row.
  good_.particles = host;
  good_.history = sim_->export_history();
  good_.step = sim_->step_count();
  good_.bar_moving = sim_->bar_moving();
  good_.drive = sim_->bar_drive();
}

template <class ExecSpace>
void RunJob<ExecSpace>::tripped(const EngineError& e) {
  if (log_ && terminal_) *log_ << "\n";
  std::ostringstream m;
  m << e.what();
  std::string saved;
  if (out_) {
    // Keep what was produced: every row so far goes to disk before the error is reported.
    out_->flush();
    m << "; the output " << out_->path() << " holds the run up to its last row";
    if (!last_row_.empty()) m << " (t = " << last_row_[0] << " s)";
    if (!settling_ && good_.step >= 0) {
      try {
        saved = write_checkpoint_of(good_.particles, good_.history, good_.step, good_.bar_moving, good_.drive);
      } catch (const IoError& io) {
        m << "; the last good state could not be saved: " << io.what();
      }
    }
  }
  if (!saved.empty())
    m << "; the last good state (step " << good_.step << ", t = " << static_cast<double>(good_.step) * schedule_.dt
      << " s) is saved in " << saved << " (granmix run --restart " << saved << " continues from it)";
  else if (settling_)
    m << "; tripped while settling: no checkpoint (nothing to resume)";
  EngineError rethrown = e;
  static_cast<std::runtime_error&>(rethrown) = std::runtime_error(m.str());
  throw rethrown;
}

template <class ExecSpace>
void RunJob<ExecSpace>::settle() {
  settled_ = SettleResult{};
  const auto host = sim_->host_state();
  settled_.threshold =
      rule_.energy_fraction * bed_energies(host).mass * gravity_norm(scene_.gravity) * measure_bed(scene_, host).rmax;
  if (schedule_.settle_steps == 0) return;
  sim_->set_bar_moving(false);
  const std::int64_t chunk = whole_steps(rule_.check_interval, schedule_.dt);
  Progress progress(log_, terminal_, resettle_keys_.empty() ? "settling" : "re-settling",
                    static_cast<double>(schedule_.settle_steps) * schedule_.dt, schedule_.settle_steps);
  int quiet_checks = 0;
  settling_ = true;
  while (settled_.steps < schedule_.settle_steps) {
    if (stop_signal() != 0) {
      settle_interrupted_ = true;
      break;
    }
    const std::int64_t n = std::min(chunk, schedule_.settle_steps - settled_.steps);
    advance(n);
    settled_.steps += n;
    const BedEnergies e = bed_energies(sim_->host_state());
    settled_.energy = e.kinetic + e.rotational;
    quiet_checks = settled_.energy < settled_.threshold ? quiet_checks + 1 : 0;
    progress.update(sim_->time(), settled_.steps);
    if (quiet_checks >= 2) {
      settled_.at_rest = true;
      break;
    }
  }
  settling_ = false;
  settled_.time = sim_->time();
  std::ostringstream note;
  note << (settle_interrupted_ ? "interrupted"
           : settled_.at_rest  ? "at rest"
                               : "settle time over")
       << ", energy " << settled_.energy << " J (rest below " << settled_.threshold << " J)";
  progress.finish(settled_.time, settled_.steps, note.str());
}

template <class ExecSpace>
void RunJob<ExecSpace>::write_row(const HostParticles& host, const Snapshot& snap) {
  const EngineRowState engine = engine_row_state(*sim_);
  const BedEnergies e = bed_energies(host);
  if (!overlap_noted_ && engine.max_overlap_ratio > kLargeOverlapNote && log_) {
    // Below the guard's limit the run goes on, but a user should know that the bed is being
    // crushed (in the paper's scene: particles jammed between the bar and an end wall).
    *log_ << "note: t = " << engine.t << " s: largest overlap " << engine.max_overlap_ratio
          << " of the reduced radius (more than " << kLargeOverlapNote
          << "; the guard stops at guard.max_overlap = " << scene_.guard.max_overlap
          << "); the time series max_overlap_ratio has every row\n";
    overlap_noted_ = true;
  }
  std::vector<double> row =
      timeseries_row(engine, e, row_stalled_steps_, snap, analysis_, reference_ ? &*reference_ : nullptr);
  row_stalled_steps_ = engine.stalled_steps;
  out_->append_row(row);
  last_row_ = std::move(row);
  row_energy_ = e.kinetic + e.rotational;
  keep_good_state(host);
}

template <class ExecSpace>
std::optional<AlignedBox> RunJob<ExecSpace>::bar_position() const {
  if (!sim_->config().has_bar) return std::nullopt;
  const BarState b = sim_->bar();
  return AlignedBox{{b.lo.x, b.lo.y, b.lo.z}, {b.hi.x, b.hi.y, b.hi.z}};
}

template <class ExecSpace>
Snapshot RunJob<ExecSpace>::snapshot_of(const HostParticles& host) const {
  Snapshot snap = make_snapshot(sim_->time(), host);
  snap.box = AlignedBox{scene_.domain.min, scene_.domain.max};
  snap.bar = bar_position();
  return snap;
}

template <class ExecSpace>
void RunJob<ExecSpace>::write_snapshot(const Snapshot& snap) {
  out_->write_snapshot(snap);
  last_snapshot_step_ = sim_->step_count();
  ++snapshots_;
}

template <class ExecSpace>
std::string RunJob<ExecSpace>::write_checkpoint() {
  return write_checkpoint_of(sim_->host_state(), sim_->export_history(), sim_->step_count(), sim_->bar_moving(),
                             sim_->bar_drive());
}

//! The state given is the one of the last row written (last_row_, out_'s counts): the current
//! one, or the last good one after a trip (no row is written between the two).
template <class ExecSpace>
std::string RunJob<ExecSpace>::write_checkpoint_of(const HostParticles& particles, const PairHistory& history,
                                                   std::int64_t step, bool bar_moving, const BarDrive& drive) {
  out_->flush();  // the rows and snapshots the checkpoint counts are on disk before it exists
  Checkpoint c;
  c.scene = to_toml(scene_);
  c.output = out_->path();
  c.version = granmix_version();
  c.backend = backend_name<ExecSpace>();
  c.threads = ExecSpace().concurrency();
  c.step = step;
  c.dt = schedule_.dt;
  c.bar_moving = bar_moving;
  c.bar_drive = drive;
  c.next_row = static_cast<std::int64_t>(out_->row_count());
  c.next_snapshot = static_cast<std::int64_t>(out_->snapshot_count());
  c.last_snapshot_step = last_snapshot_step_;
  c.steps_per_row = schedule_.steps_per_row;
  c.steps_per_snapshot = schedule_.steps_per_snapshot;
  c.extent = extent_;
  c.settle_steps = settled_.steps;
  c.settle_time = settled_.time;
  c.settle_energy = settled_.energy;
  c.settle_threshold = settled_.threshold;
  c.settle_at_rest = settled_.at_rest;
  c.particles = particles;
  c.history = history;
  c.row_columns = out_->columns();
  c.last_row = last_row_;
  if (reference_) store_position_reference(*reference_, c);
  granmix::write_checkpoint(checkpoint_path_, c);
  last_checkpoint_ = checkpoint_path_;
  return checkpoint_path_;
}

template <class ExecSpace>
void RunJob<ExecSpace>::create_output(const std::string& path) {
  RunAttributes a;
  a.scene = to_toml(scene_);
  a.version = granmix_version();
  a.backend = backend_name<ExecSpace>();
  a.threads = ExecSpace().concurrency();
  a.dt = schedule_.dt;
  out_ = std::make_unique<OutputFile>(OutputFile::create(path, a, timeseries_column_names()));
}

template <class ExecSpace>
void RunJob<ExecSpace>::start_restart() {
  const RestartPoint& r = *restart_;
  const std::string& path = scene_.output.file;
  if (r.append) {
    try {
      truncate_output_for_restart(path, r.next_row, r.next_snapshot, r.row_columns, r.last_row, to_toml(scene_));
      out_ = std::make_unique<OutputFile>(OutputFile::append(path));
    } catch (const IoError& e) {
      throw InputError("--restart",
                       std::string("--restart: ") + e.what() + "; to continue into a new file instead, give -o NEW.h5");
    }
    add_newer_columns();
    if (out_->columns() != timeseries_column_names())
      throw InputError("--restart", "--restart: the /timeseries columns of " + path +
                                        " differ from this granmix's; give -o NEW.h5 to continue into a new file");
    snapshots_ = out_->snapshot_count();
    last_snapshot_step_ = r.last_snapshot_step;
    last_row_ = r.last_row;
    // A column added to an older output has no value in the checkpoint's row either: NaN, as the file reads.
    last_row_.resize(out_->columns().size(), std::numeric_limits<double>::quiet_NaN());
    row_energy_ = row_energy(last_row_);
    keep_good_state(sim_->host_state());
    if (log_)
      *log_ << "granmix " << granmix_version() << ": " << sim_->device_state().size() << " particles on "
            << backend_name<ExecSpace>() << ", dt = " << schedule_.dt << " s; continuing " << path << " after row "
            << r.next_row - 1 << " and snapshot " << r.next_snapshot - 1 << "\n";
  } else {
    create_output(path);
    const auto host = sim_->host_state();
    const Snapshot snap = snapshot_of(host);
    write_row(host, snap);
    write_snapshot(snap);
    if (log_)
      *log_ << "granmix " << granmix_version() << ": " << sim_->device_state().size() << " particles on "
            << backend_name<ExecSpace>() << ", dt = " << schedule_.dt << " s; a new output " << path
            << " from the checkpoint's state at t = " << sim_->time() << " s\n";
  }
}

template <class ExecSpace>
void RunJob<ExecSpace>::add_newer_columns() {
  const std::vector<std::string>& want = timeseries_column_names();
  const std::vector<std::string> have = out_->columns();
  if (have.size() >= want.size() || !std::equal(have.begin(), have.end(), want.begin())) return;
  for (std::size_t k = have.size(); k < want.size(); ++k) out_->add_column(want[k]);
  if (log_)
    *log_ << "note: --restart: " << out_->path() << " was written by an older granmix: its /timeseries gains "
          << want.size() - have.size() << " columns (" << want[have.size()] << " ...), NaN in its earlier rows\n";
}

template <class ExecSpace>
void RunJob<ExecSpace>::start() {
  if (restart_) {
    start_restart();
  } else {
    create_output(scene_.output.file);
    const int threads = ExecSpace().concurrency();
    if (log_)
      *log_ << "granmix " << granmix_version() << ": " << sim_->device_state().size() << " particles on "
            << backend_name<ExecSpace>() << " (" << threads << " thread" << (threads == 1 ? "" : "s")
            << "), dt = " << schedule_.dt << " s; a row every " << schedule_.steps_per_row
            << " steps, a snapshot every " << schedule_.steps_per_snapshot << " steps, a checkpoint every "
            << schedule_.steps_per_checkpoint << " steps; output " << out_->path() << "\n";
    settle();
    if (settle_interrupted_) return;
    sim_->reset_clock(0);
    sim_->set_bar_moving(true);
    const auto host = sim_->host_state();
    const Snapshot snap = snapshot_of(host);
    if (scene_.analysis.doucet) reference_ = position_reference(snap);
    write_row(host, snap);
    write_snapshot(snap);
  }
  const std::int64_t first = sim_->step_count();
  progress_ =
      std::make_unique<Progress>(log_, terminal_, "running", static_cast<double>(schedule_.total_steps) * schedule_.dt,
                                 schedule_.total_steps - first);
}

template <class ExecSpace>
bool RunJob<ExecSpace>::done() const {
  return settle_interrupted_ || sim_->step_count() >= schedule_.total_steps;
}

template <class ExecSpace>
void RunJob<ExecSpace>::advance_row() {
  const std::int64_t n = std::min(schedule_.steps_per_row, schedule_.total_steps - sim_->step_count());
  if (n <= 0 || settle_interrupted_) return;
  advance(n);
  const auto host = sim_->host_state();
  check_energy_jump(host);
  const Snapshot snap = snapshot_of(host);
  write_row(host, snap);
  const std::int64_t step = sim_->step_count();
  if (step % schedule_.steps_per_snapshot == 0) write_snapshot(snap);
  // The end of the run writes its own checkpoint (finish), after a last snapshot.
  if (step % schedule_.steps_per_checkpoint == 0 && step < schedule_.total_steps) write_checkpoint();
  progress_->update(sim_->time(), step - (restart_ ? restart_->step : 0));
}

template <class ExecSpace>
void RunJob<ExecSpace>::check_energy_jump(const HostParticles& host) {
  const BedEnergies e = bed_energies(host);
  const double now = e.kinetic + e.rotational;
  if (!energy_rule_.tripped(row_energy_, now)) return;
  tripped(energy_jump_error(energy_rule_, host, row_energy_, now, sim_->step_count(), sim_->time(), schedule_.dt));
}

template <class ExecSpace>
RunSummary RunJob<ExecSpace>::summary_so_far() {
  RunSummary s;
  s.output = scene_.output.file;
  s.checkpoint = last_checkpoint_;
  s.start_step = restart_ ? restart_->step : 0;
  if (out_) {
    s.output = out_->path();
    s.rows = out_->row_count();
    s.snapshots = out_->snapshot_count();
    out_->close();
    out_.reset();
  }
  s.particles = sim_->device_state().size();
  s.settle_steps = settled_.steps;
  s.steps = sim_->step_count();
  s.t_end = sim_->time();
  s.stepping_seconds = stepping_seconds_;
  s.interrupted_settling = settle_interrupted_;
  return s;
}

template <class ExecSpace>
RunSummary RunJob<ExecSpace>::finish() {
  if (sim_->step_count() != last_snapshot_step_) write_snapshot(snapshot_of(sim_->host_state()));
  write_checkpoint();
  if (progress_ && schedule_.total_steps > 0)
    progress_->finish(sim_->time(), sim_->step_count() - (restart_ ? restart_->step : 0));
  RunSummary s = summary_so_far();
  std::string note;
  if (const auto p = write_timeseries_summary(s.output, scene_, &note)) {
    s.has_p_b = true;
    s.p_b = p->P_B;
  } else if (log_ && schedule_.total_steps > 0) {
    *log_ << "note: " << note << "\n";
  }
  s.wall_seconds = seconds_since(started_);
  return s;
}

template <class ExecSpace>
RunSummary RunJob<ExecSpace>::interrupt(int signal) {
  if (!settle_interrupted_ && out_) write_checkpoint();
  if (progress_) progress_->finish(sim_->time(), sim_->step_count() - (restart_ ? restart_->step : 0), "interrupted");
  RunSummary s = summary_so_far();
  s.signal = signal;
  s.wall_seconds = seconds_since(started_);
  return s;
}

template <class ExecSpace>
RunSummary RunJob<ExecSpace>::run() {
  start();
  return run_remaining();
}

template <class ExecSpace>
RunSummary RunJob<ExecSpace>::run_remaining() {
  while (!done()) {
    if (const int sig = stop_signal()) return interrupt(sig);
    advance_row();
  }
  if (settle_interrupted_) return interrupt(stop_signal());
  return finish();
}

template class RunJob<Kokkos::Serial>;
#ifdef KOKKOS_ENABLE_OPENMP
template class RunJob<Kokkos::OpenMP>;
#endif
#ifdef KOKKOS_ENABLE_CUDA
template class RunJob<Kokkos::Cuda>;
#endif

int run_job(const RunOptions& options) {
  const Scene scene = resolve_scene(options);  // everything about the input is checked first
  const Backend backend = options.backend.empty() ? default_backend() : parse_backend(options.backend);
  KokkosSession session(backend, options.threads);
  std::ostream* log = options.quiet ? nullptr : &std::cerr;
  const bool terminal = isatty(STDERR_FILENO) == 1;
  // The handlers go in once the job is built: before that (bed insertion can take a while)
  // there is nothing to checkpoint, and SIGINT/SIGTERM end the process as usual.
  struct Handlers {
    Handlers() { install_stop_handlers(); }
    ~Handlers() { remove_stop_handlers(); }
  };
  const RunSummary summary = dispatch_backend(backend, [&](auto space) {
    RunJob<decltype(space)> job(scene, options, log, terminal);
    Handlers handlers;
    return job.run();
  });
  if (summary.signal != 0) {
    std::cerr << "granmix: stopped by " << signal_name(summary.signal) << " at t = " << summary.t_end << " s";
    if (summary.interrupted_settling)
      std::cerr << " while settling; no checkpoint (nothing to resume: run again)\n";
    else
      std::cerr << "; wrote " << summary.checkpoint << " and " << summary.output << " (" << summary.rows << " rows, "
                << summary.snapshots << " snapshots)\n  continue with: granmix run --restart " << summary.checkpoint
                << "\n";
    return 128 + summary.signal;
  }
  print_summary(std::cout, summary);
  return 0;
}

}  // namespace granmix
