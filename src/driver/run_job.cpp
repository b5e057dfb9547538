// The run sequence of `granmix run` (see run_job.hpp).
#include "driver/run_job.hpp"

#include "driver/backend.hpp"
#include <io/checkpoint.hpp>
#include <io/output_truncation.hpp>
#include "driver/observables.hpp"
#include "driver/run_analysis.hpp"
#include "driver/stop_signal.hpp"

#include <granmix/float_index.hpp>
#include <io/reader.hpp>
#include <scene/input_error.hpp>

#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstring>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>

namespace granmix {

namespace {

template <class ExecSpace>
const char* backend_name() {
  return std::is_same_v<ExecSpace, Kokkos::Serial> ? "serial" : "openmp";
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double gravity_norm(const Scene& s) {
  return std::sqrt(s.gravity[0] * s.gravity[0] + s.gravity[1] * s.gravity[1] + s.gravity[2] * s.gravity[2]);
}

//! A number for messages: %g, 6 significant digits ("1e+308", not 309 digits).
std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

//! Counts of steps stay below 2^53 (exact in a double, far from int64 overflow): beyond it a
//! duration or interval is absurd for the dt (2^53 steps of 1 us are 285 years).
constexpr double kMaxSteps = 9007199254740992.0;

std::int64_t whole_steps(double interval, double dt, const char* key = "time.duration") {
  const double steps = interval / dt;
  if (!(steps < kMaxSteps))
    throw InputError(key, std::string("scene error: ") + key + " = " + num(interval) + " s is " +
                              num(steps) + " steps of dt = " + num(dt) +
                              " s: must be fewer than 2^53 steps");
  return clamped_round(steps, 1, static_cast<std::int64_t>(kMaxSteps));
}

//! The engine needs masses and moments of inertia > 0: an absurd density or radius can
//! underflow them (or overflow to inf). Throws InputError naming material.density.
void check_bed_masses(const HostParticles& p, const Scene& s) {
  for (int i = 0; i < p.size(); ++i)
    if (!std::isnormal(p.mass(i)) || !std::isnormal(p.inertia(i)) || !(p.mass(i) > 0) || !(p.inertia(i) > 0))
      throw InputError("material.density", "scene error: material.density = " + num(s.material.density) +
                                               " kg/m^3 gives particle " + std::to_string(i) + " (r = " +
                                               num(p.radius(i)) + " m) a mass of " + num(p.mass(i)) + " kg and " +
                                               "a moment of inertia of " + num(p.inertia(i)) +
                                               " kg m^2: both must be finite and > 0");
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

//! The overrides a restart accepts: the rest of the scene is the checkpoint's.
bool restart_override_allowed(const std::string& o) {
  const auto eq = o.find('=');
  std::string key = o.substr(0, eq);
  key.erase(0, key.find_first_not_of(" \t"));
  key.erase(key.find_last_not_of(" \t") + 1);
  // The guard's limits only decide when a run stops, not its trajectory: after a trip, the
  // last good state continues with a changed limit.
  return key == "time.duration" || key == "output.checkpoint_interval" || key.rfind("guard.", 0) == 0;
}

//! A row's largest overlap ratio above this is noted once in the log.
constexpr double kLargeOverlapNote = 0.5;

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  return std::filesystem::equivalent(a, b, ec) && !ec;
}

//! A note when rounding to whole steps changed an interval noticeably.
void note_rounding(std::ostream* log, const char* key, double wanted, std::int64_t steps, double dt) {
  const double got = static_cast<double>(steps) * dt;
  if (log && std::fabs(got - wanted) > 1e-9 * wanted)
    *log << "note: " << key << " = " << wanted << " s is " << steps << " steps of dt = " << dt << " s, i.e. " << got
         << " s\n";
}

}  // namespace

std::string restart_output_path(const std::string& checkpoint, const std::string& recorded_output) {
  return (std::filesystem::path(checkpoint).parent_path() / std::filesystem::path(recorded_output).filename()).string();
}

namespace {

Scene resolve_restart_scene(const RunOptions& o) {
  if (!o.scene_file.empty())
    throw InputError("--restart", "--restart takes the scene from the checkpoint; do not give a scene file too");
  if (!o.initial_file.empty()) throw InputError("--restart", "--restart and --initial exclude each other");
  if (!o.initial_checkpoint.empty())
    throw InputError("--restart", "--restart and --initial-checkpoint exclude each other (--restart continues the "
                                  "checkpoint's run, --initial-checkpoint starts a new one from its state)");
  if (o.settle_only) throw InputError("--restart", "--restart and --settle-only exclude each other");
  for (const std::string& ov : o.overrides)
    if (!restart_override_allowed(ov))
      throw InputError("--restart", "--restart: cannot override '" + ov +
                                        "': a restart continues the checkpoint's scene; only time.duration, "
                                        "output.checkpoint_interval and the guard.* limits may change");
  CheckpointHeader header;
  try {
    header = read_checkpoint_header(o.restart_file);
  } catch (const IoError& e) {
    throw InputError("--restart", std::string("--restart: ") + e.what());
  }
  const std::string origin = o.restart_file + ":/scene";
  const Scene stored = parse_scene(header.scene, {}, origin);
  Scene s = parse_scene(header.scene, o.overrides, origin);
  // The window that defaulted to [0, duration] follows a new duration.
  if (s.time.duration != stored.time.duration && stored.analysis.window[0] == 0 &&
      stored.analysis.window[1] == stored.time.duration)
    s.analysis.window = {0.0, s.time.duration};
  s.output.file = o.output_file.empty() ? restart_output_path(o.restart_file, header.output) : o.output_file;
  if (same_file(s.output.file, o.restart_file))
    throw InputError("-o", "the output " + s.output.file + " is the --restart checkpoint; it would be overwritten");
  if (!(header.dt > 0) || !std::isfinite(header.dt) || header.step < 0)
    throw InputError("--restart", "--restart: " + o.restart_file + ": bad checkpoint clock (step, dt)");
  const double t_end = s.time.duration, t_ckpt = static_cast<double>(header.step) * header.dt;
  if (!(make_schedule(s, header.dt, false, false).total_steps > header.step))
    throw InputError("time.duration", "--restart: the checkpoint is at t = " + num(t_ckpt) +
                                          " s, time.duration = " + num(t_end) +
                                          " s is not later; continue with --set time.duration=T for a T > " +
                                          num(t_ckpt));
  return s;
}

}  // namespace

Scene resolve_scene(const RunOptions& o) {
  if (!o.restart_file.empty()) return resolve_restart_scene(o);
  Scene s;
  s = o.scene_file.empty() ? default_scene(o.overrides) : load_scene_file(o.scene_file, o.overrides);
  if (!o.initial_file.empty() && !o.initial_checkpoint.empty())
    throw InputError("--initial-checkpoint", "--initial and --initial-checkpoint exclude each other: give one bed");
  const bool initial = !o.initial_file.empty() || !o.initial_checkpoint.empty();
  if (s.time.duration == 0) {
    // time.duration = 0 means the same as --settle-only.
    if (initial || s.time.settle == 0)
      throw InputError("time.duration", "scene error: time.duration = 0 only settles the bed, but " +
                                            std::string(!initial ? "time.settle = 0" : "--initial skips settling") +
                                            ": nothing to run (allowed: time.duration > 0, or time.settle > 0 without --initial)");
  }
  if (!o.output_file.empty()) s.output.file = o.output_file;
  // Counts of steps for a given dt are checked in make_schedule; this catches absurd
  // durations early for a dt the scene fixes.
  if (!s.time.dt_auto) make_schedule(s, s.time.dt, s.time.settle > 0, false);
  return s;
}

Schedule make_schedule(const Scene& s, double dt, bool settle, bool settle_only) {
  Schedule k;
  k.dt = dt;
  k.steps_per_row = whole_steps(s.output.timeseries_interval, dt, "output.timeseries_interval");
  const auto rows_of = [&k, dt](double interval, const char* key) {
    const double rows = static_cast<double>(whole_steps(interval, dt, key)) / k.steps_per_row;
    return clamped_round(rows, 1, static_cast<std::int64_t>(kMaxSteps)) * k.steps_per_row;
  };
  k.steps_per_snapshot = rows_of(s.output.snapshot_interval, "output.snapshot_interval");
  k.steps_per_checkpoint = rows_of(s.output.checkpoint_interval, "output.checkpoint_interval");
  k.total_steps = settle_only ? 0 : whole_steps(s.time.duration, dt, "time.duration");
  k.settle_steps = settle && s.time.settle > 0 ? whole_steps(s.time.settle, dt, "time.settle") : 0;
  return k;
}

const std::vector<std::string>& timeseries_column_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n{"t",           "kinetic_energy", "rotational_energy", "max_overlap_ratio",
                               "bar_x",       "bar_position",   "bar_force_x",       "bar_stalled_steps"};
    for (const std::string& c : analysis::state_columns()) n.push_back(c);
    return n;
  }();
  return names;
}

void print_summary(std::ostream& out, const RunSummary& s) {
  const std::int64_t steps = s.settle_steps + s.steps;
  const double rate = s.stepping_seconds > 0 ? static_cast<double>(steps) * s.particles / s.stepping_seconds : 0;
  out << "done: " << s.particles << " particles, " << s.settle_steps << " settling + " << s.steps
      << " steps to t = " << s.t_end << " s in " << format_duration(s.wall_seconds) << " ("
      << format_duration(s.stepping_seconds) << " stepping, " << std::setprecision(3) << rate << std::setprecision(6)
      << " particle-steps/s)\n";
  if (s.start_step > 0) out << "  (continued from a checkpoint at step " << s.start_step << ")\n";
  out << "wrote " << s.output << ": " << s.rows << " timeseries rows, " << s.snapshots << " snapshots\n";
  if (s.has_p_b)
    out << "  P_B = " << 100 * s.p_b << " cm/s over analysis.window (from /timeseries; /summary in the file)\n";
  if (!s.checkpoint.empty())
    out << "  checkpoint: " << s.checkpoint << " (continue: granmix run --restart " << s.checkpoint
        << " --set time.duration=T)\n";
  std::string xdmf = s.output;
  const auto slash = xdmf.find_last_of('/');
  const auto dot = xdmf.find_last_of('.');
  xdmf = (dot != std::string::npos && (slash == std::string::npos || dot > slash) ? xdmf.substr(0, dot) : xdmf) + ".xdmf";
  out << "  read it:  python3 -c \"import h5py; f = h5py.File('" << s.output
      << "', 'r'); print(list(f['timeseries']), f['timeseries/kinetic_energy'][-1])\"\n";
  out << "  view it:  open " << xdmf << " in ParaView\n";
}

template <class ExecSpace>
RunJob<ExecSpace>::RunJob(Scene scene, const RunOptions& options, std::ostream* log, bool terminal)
    : scene_(std::move(scene)), options_(options), log_(log), terminal_(terminal),
      started_(std::chrono::steady_clock::now()) {
  if (options_.restart_file.empty() && scene_.time.duration == 0) options_.settle_only = true;
  checkpoint_path_ = checkpoint_path(scene_.output.file);
  if (!options_.restart_file.empty()) {
    Checkpoint c;
    try {
      c = read_checkpoint(options_.restart_file);
    } catch (const IoError& e) {
      throw InputError("--restart", std::string("--restart: ") + e.what());
    }
    auto bad = [this](const std::string& why) {
      return InputError("--restart", "--restart " + options_.restart_file + ": " + why);
    };
    extent_ = c.extent;
    const EngineConfig config = make_engine_config(scene_, extent_);
    if (std::memcmp(&config.dt, &c.dt, sizeof c.dt) != 0)
      throw bad("its scene and bed extent give dt = " + num(config.dt) + " s, it was written with dt = " +
                num(c.dt) + " s");
    schedule_ = make_schedule(scene_, config.dt, false, false);
    if (schedule_.steps_per_row != c.steps_per_row || schedule_.steps_per_snapshot != c.steps_per_snapshot)
      throw bad("its schedule (steps per row, per snapshot) differs from its scene's");
    if (schedule_.total_steps <= c.step) throw bad("time.duration is not later than the checkpoint");
    RestartPoint r;
    r.checkpoint = options_.restart_file;
    r.step = c.step;
    r.next_row = c.next_row;
    r.next_snapshot = c.next_snapshot;
    r.last_snapshot_step = c.last_snapshot_step;
    r.row_columns = c.row_columns;
    r.last_row = c.last_row;
    r.append = options_.output_file.empty() ||
               same_file(options_.output_file, restart_output_path(options_.restart_file, c.output));
    restart_ = r;
    settled_.steps = c.settle_steps;
    settled_.time = c.settle_time;
    settled_.energy = c.settle_energy;
    settled_.threshold = c.settle_threshold;
    settled_.at_rest = c.settle_at_rest;
    apply_time_step_check(scene_, extent_, config.dt, log_);
    sim_ = std::make_unique<Simulation<ExecSpace>>(config, c.particles, StartMode::resume);
    sim_->import_history(c.history);
    sim_->reset_clock(c.step);
    sim_->set_bar_moving(c.bar_moving);
    sim_->set_bar_drive(c.bar_drive);
    row_stalled_steps_ = c.bar_drive.stalled_steps;
    if (log_)
      *log_ << "note: --restart: continuing from " << options_.restart_file << " at t = " << c.time() << " s (step "
            << c.step << ") to t = " << static_cast<double>(schedule_.total_steps) * schedule_.dt << " s\n";
  } else {
    const bool from_checkpoint = !options_.initial_checkpoint.empty();
    const bool from_file = !options_.initial_file.empty() || from_checkpoint;
    PreparedBed bed;
    if (from_file) {
      const std::string& initial_path = from_checkpoint ? options_.initial_checkpoint : options_.initial_file;
      const char* option = from_checkpoint ? "--initial-checkpoint" : "--initial";
      if (same_file(initial_path, scene_.output.file))
        throw InputError("-o", "the output " + scene_.output.file + " is the " + option + " file; it would be overwritten");
      if (from_checkpoint) {
        InitialState initial = read_initial_checkpoint(initial_path, scene_);
        bed.particles = std::move(initial.particles);
        // The bed's own extent: with the bed's forces the engine is the one the bed settled in.
        bed.extent = *initial.extent;
        initial_history_ = std::move(initial.history);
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
    extent_ = bed.extent;
    const EngineConfig config = make_engine_config(scene_, bed);
    schedule_ = make_schedule(scene_, config.dt, !from_file, options_.settle_only);
    if (!resettle_keys_.empty() && scene_.time.resettle > 0 && !options_.settle_only)
      schedule_.settle_steps = whole_steps(scene_.time.resettle, config.dt, "time.resettle");
    note_rounding(log_, "output.timeseries_interval", scene_.output.timeseries_interval, schedule_.steps_per_row, config.dt);
    note_rounding(log_, "output.snapshot_interval", scene_.output.snapshot_interval, schedule_.steps_per_snapshot, config.dt);
    if (!options_.settle_only) note_rounding(log_, "time.duration", scene_.time.duration, schedule_.total_steps, config.dt);
    apply_time_step_check(scene_, extent_, config.dt, log_);
    sim_ = std::make_unique<Simulation<ExecSpace>>(config, bed.particles,
                                                   initial_history_ ? StartMode::resume : StartMode::fresh);
    if (initial_history_) sim_->import_history(*initial_history_);
    initial_history_.reset();
  }
  note_rounding(log_, "output.checkpoint_interval", scene_.output.checkpoint_interval, schedule_.steps_per_checkpoint,
                schedule_.dt);

  // The analysis columns' parameters, once: the radius range and the floor do not change.
  const auto host = sim_->host_state();
  const double bed_mass = bed_energies(host).mass, g = gravity_norm(scene_);
  energy_rule_.energy_jump = scene_.guard.energy_jump;
  energy_rule_.floor = g > 0 ? bed_mass * g * extent_.rmax : 0.5 * bed_mass * 1.0 * 1.0;
  std::vector<double> radii(static_cast<std::size_t>(host.size()));
  for (int i = 0; i < host.size(); ++i) radii[static_cast<std::size_t>(i)] = host.radius(i);
  try {
    analysis_ = analysis::analysis_params(scene_, radii);
    // H_PB's columns cover the domain's footprint; a footprint of millions of particle
    // diameters (an absurd domain) would need gigabytes per row.
    double columns = 1;
    for (int k = 0; k < 2; ++k)
      columns *= std::max(1.0, std::floor((analysis_->bed.hi[k] - analysis_->bed.lo[k]) / analysis_->bed.column));
    if (!(columns <= 1e7))
      throw std::invalid_argument("the domain's footprint is " + num(columns) +
                                  " H_PB columns of one largest diameter (at most 1e7)");
  } catch (const std::invalid_argument& e) {
    analysis_.reset();
    if (log_) *log_ << "note: no analysis columns for this scene (they hold NaN): " << e.what() << "\n";
  }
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
      rule_.energy_fraction * bed_energies(host).mass * gravity_norm(scene_) * measure_bed(scene_, host).rmax;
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
  note << (settle_interrupted_ ? "interrupted" : settled_.at_rest ? "at rest" : "settle time over") << ", energy "
       << settled_.energy << " J (rest below " << settled_.threshold << " J)";
  progress.finish(settled_.time, settled_.steps, note.str());
}

template <class ExecSpace>
void RunJob<ExecSpace>::write_row(const HostParticles& host, const Snapshot& snap) {
  const double t = sim_->time();
  const BedEnergies e = bed_energies(host);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const bool has_bar = sim_->config().has_bar;
  const double bar_x = has_bar ? sim_->bar_state(t).lo.x : nan;
  const double bar_position = has_bar ? sim_->bar().lo.x : nan;
  const double bar_force = sim_->bar_force_x();
  const std::int64_t stalled = sim_->bar_drive().stalled_steps;
  // The engine's max reduction starts from the lowest double, which it returns when nothing
  // touches; the time series records that as no overlap.
  const double overlap = std::max(0.0, sim_->max_overlap_ratio());
  if (!overlap_noted_ && overlap > kLargeOverlapNote && log_) {
    // Below the guard's limit the run goes on, but a user should know that the bed is being
    // crushed (in the paper's scene: particles jammed between the bar and an end wall).
    *log_ << "note: t = " << t << " s: largest overlap " << overlap
          << " of the reduced radius (more than " << kLargeOverlapNote << "; the guard stops at guard.max_overlap = "
          << scene_.guard.max_overlap << "); the time series max_overlap_ratio has every row\n";
    overlap_noted_ = true;
  }
  std::vector<double> row{t,     e.kinetic,    e.rotational, overlap,
                          bar_x, bar_position, bar_force,    static_cast<double>(stalled - row_stalled_steps_)};
  row_stalled_steps_ = stalled;
  if (analysis_) {
    const std::vector<double> a = analysis::to_row(analysis::analyze_state(snap.x, snap.v, snap.r, *analysis_));
    row.insert(row.end(), a.begin(), a.end());
  } else {
    row.resize(timeseries_column_names().size(), nan);
  }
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
std::string RunJob<ExecSpace>::write_checkpoint_of(const HostParticles& particles,
                                                   const PairHistory& history, std::int64_t step, bool bar_moving,
                                                   const BarDrive& drive) {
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
  granmix::write_checkpoint(checkpoint_path_, c);
  last_checkpoint_ = checkpoint_path_;
  return checkpoint_path_;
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
      throw InputError("--restart", std::string("--restart: ") + e.what() +
                                        "; to continue into a new file instead, give -o NEW.h5");
    }
    if (out_->columns() != timeseries_column_names())
      throw InputError("--restart", "--restart: the /timeseries columns of " + path +
                                        " differ from this granmix's; give -o NEW.h5 to continue into a new file");
    snapshots_ = out_->snapshot_count();
    last_snapshot_step_ = r.last_snapshot_step;
    last_row_ = r.last_row;
    // Columns 1 and 2 are kinetic_energy and rotational_energy (timeseries_column_names()).
    row_energy_ = last_row_.size() > 2 ? last_row_[1] + last_row_[2] : 0;
    keep_good_state(sim_->host_state());
    if (log_)
      *log_ << "granmix " << granmix_version() << ": " << sim_->device_state().size() << " particles on "
            << backend_name<ExecSpace>() << ", dt = " << schedule_.dt << " s; continuing " << path << " after row "
            << r.next_row - 1 << " and snapshot " << r.next_snapshot - 1 << "\n";
  } else {
    RunAttributes a;
    a.scene = to_toml(scene_);
    a.version = granmix_version();
    a.backend = backend_name<ExecSpace>();
    a.threads = ExecSpace().concurrency();
    a.dt = schedule_.dt;
    out_ = std::make_unique<OutputFile>(OutputFile::create(path, a, timeseries_column_names()));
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
void RunJob<ExecSpace>::start() {
  if (restart_) {
    start_restart();
  } else {
    RunAttributes a;
    a.scene = to_toml(scene_);
    a.version = granmix_version();
    a.backend = backend_name<ExecSpace>();
    a.threads = ExecSpace().concurrency();
    a.dt = schedule_.dt;
    out_ = std::make_unique<OutputFile>(OutputFile::create(scene_.output.file, a, timeseries_column_names()));
    if (log_)
      *log_ << "granmix " << granmix_version() << ": " << sim_->device_state().size() << " particles on "
            << a.backend << " (" << a.threads << " thread" << (a.threads == 1 ? "" : "s") << "), dt = " << a.dt
            << " s; a row every " << schedule_.steps_per_row << " steps, a snapshot every "
            << schedule_.steps_per_snapshot << " steps, a checkpoint every " << schedule_.steps_per_checkpoint
            << " steps; output " << out_->path() << "\n";
    settle();
    if (settle_interrupted_) return;
    sim_->reset_clock(0);
    sim_->set_bar_moving(true);
    const auto host = sim_->host_state();
    const Snapshot snap = snapshot_of(host);
    write_row(host, snap);
    write_snapshot(snap);
  }
  const std::int64_t first = sim_->step_count();
  progress_ = std::make_unique<Progress>(log_, terminal_, "running", static_cast<double>(schedule_.total_steps) * schedule_.dt,
                                         schedule_.total_steps - first);
}

template <class ExecSpace>
bool RunJob<ExecSpace>::done() const {
  return settle_interrupted_ || sim_->step_count() >= schedule_.total_steps;
}

template <class ExecSpace>
void RunJob<ExecSpace>::step() {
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
  GlobalId fastest = -1;
  double fastest_v2 = -1;
  for (int i = 0; i < host.size(); ++i) {
    const double v2 = host.v(i, 0) * host.v(i, 0) + host.v(i, 1) * host.v(i, 1) + host.v(i, 2) * host.v(i, 2);
    if (v2 > fastest_v2 || (v2 == fastest_v2 && host.gid(i) < fastest)) {
      fastest_v2 = v2;
      fastest = host.gid(i);
    }
  }
  std::ostringstream m;
  m << "stability guard tripped at step " << sim_->step_count() << " (t = " << sim_->time() << " s, dt = " << schedule_.dt
    << " s): the bed's kinetic energy jumped from " << row_energy_ << " J to " << now << " J within one row (limit "
    << energy_rule_.energy_jump << " x max(previous, floor " << energy_rule_.floor << " J)); fastest particle id "
    << fastest << " at " << std::sqrt(fastest_v2) << " m/s; suggested dt <= " << 0.5 * schedule_.dt << " s";
  EngineError err(m.str(), kErrorEnergyJump);
  err.step = sim_->step_count();
  err.time = sim_->time();
  err.dt = schedule_.dt;
  err.suggested_dt = 0.5 * schedule_.dt;
  tripped(err);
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
    step();
  }
  if (settle_interrupted_) return interrupt(stop_signal());
  return finish();
}

template class RunJob<Kokkos::Serial>;
#ifdef KOKKOS_ENABLE_OPENMP
template class RunJob<Kokkos::OpenMP>;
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
  RunSummary summary;
#ifdef KOKKOS_ENABLE_OPENMP
  if (backend == Backend::openmp) {
    RunJob<Kokkos::OpenMP> job(scene, options, log, terminal);
    Handlers handlers;
    summary = job.run();
  }
#endif
  if (backend == Backend::serial) {
    RunJob<Kokkos::Serial> job(scene, options, log, terminal);
    Handlers handlers;
    summary = job.run();
  }
  if (summary.signal != 0) {
    std::cerr << "granmix: stopped by " << signal_name(summary.signal) << " at t = " << summary.t_end << " s";
    if (summary.interrupted_settling)
      std::cerr << " while settling; no checkpoint (nothing to resume: run again)\n";
    else
      std::cerr << "; wrote " << summary.checkpoint << " and " << summary.output << " (" << summary.rows
                << " rows, " << summary.snapshots << " snapshots)\n  continue with: granmix run --restart "
                << summary.checkpoint << "\n";
    return 128 + summary.signal;
  }
  print_summary(std::cout, summary);
  return 0;
}

}  // namespace granmix
