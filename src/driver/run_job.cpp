// The run sequence of `granmix run` (see run_job.hpp).
#include "driver/run_job.hpp"

#include "driver/backend.hpp"
#include "driver/observables.hpp"

#include <io/reader.hpp>

#include <unistd.h>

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

std::int64_t whole_steps(double interval, double dt) {
  return std::max<std::int64_t>(1, std::llround(interval / dt));
}

//! A note when rounding to whole steps changed an interval noticeably.
void note_rounding(std::ostream* log, const char* key, double wanted, std::int64_t steps, double dt) {
  const double got = static_cast<double>(steps) * dt;
  if (log && std::fabs(got - wanted) > 1e-9 * wanted)
    *log << "note: " << key << " = " << wanted << " s is " << steps << " steps of dt = " << dt << " s, i.e. " << got
         << " s\n";
}

}  // namespace

Scene resolve_scene(const RunOptions& o) {
  Scene s;
  try {
    s = o.scene_file.empty() ? default_scene(o.overrides) : load_scene_file(o.scene_file, o.overrides);
  } catch (const InputError& e) {
    // A scene needs duration > 0; "settle, then stop" is its own flag.
    if (e.key() != "time.duration") throw;
    throw InputError(e.key(), std::string(e.what()) + " (to only settle the bed, use --settle-only)");
  }
  if (!o.output_file.empty()) s.output.file = o.output_file;
  return s;
}

Schedule make_schedule(const Scene& s, double dt, bool settle, bool settle_only) {
  Schedule k;
  k.dt = dt;
  k.steps_per_row = whole_steps(s.output.timeseries_interval, dt);
  const double rows_per_snapshot = static_cast<double>(whole_steps(s.output.snapshot_interval, dt)) / k.steps_per_row;
  k.steps_per_snapshot = std::max<std::int64_t>(1, std::llround(rows_per_snapshot)) * k.steps_per_row;
  k.total_steps = settle_only ? 0 : whole_steps(s.time.duration, dt);
  k.settle_steps = settle && s.time.settle > 0 ? whole_steps(s.time.settle, dt) : 0;
  return k;
}

const std::vector<std::string>& timeseries_column_names() {
  static const std::vector<std::string> names{"t", "kinetic_energy", "rotational_energy", "max_overlap_ratio", "bar_x"};
  return names;
}

ParticleStore<Kokkos::HostSpace> read_initial_bed(const std::string& path, const Scene& s) {
  Snapshot snap;
  try {
    snap = read_last_snapshot(path);
  } catch (const IoError& e) {
    throw InputError("--initial", std::string("--initial: ") + e.what());
  }
  auto bad = [&path](std::size_t row, const std::string& why) {
    return InputError("--initial", "--initial " + path + ": last snapshot, row " + std::to_string(row) + ": " + why);
  };
  if (snap.size() == 0) throw InputError("--initial", "--initial " + path + ": the last snapshot has no particles");
  for (std::size_t i = 0; i < snap.size(); ++i) {
    for (std::size_t k = 0; k < 3; ++k)
      if (!std::isfinite(snap.x[3 * i + k]) || !std::isfinite(snap.v[3 * i + k]) || !std::isfinite(snap.w[3 * i + k]))
        throw bad(i, "non-finite position or velocity");
    if (!(snap.r[i] > 0) || !std::isfinite(snap.r[i])) throw bad(i, "radius must be > 0");
    if (i > 0 && snap.id[i] <= snap.id[i - 1]) throw bad(i, "ids are not unique and increasing");
    for (int w = 0; w < 6; ++w) {
      const int axis = w / 2;
      const double c = snap.x[3 * i + axis];
      if (s.domain.walls[w] && (w % 2 == 0 ? c < s.domain.min[axis] : c > s.domain.max[axis]))
        throw bad(i, std::string("centre beyond the wall ") + kWallNames[w]);
    }
    if (s.stirrer) {
      const double* p = &snap.x[3 * i];
      const StirrerSpec& b = *s.stirrer;
      if (p[0] > b.start[0] && p[0] < b.start[0] + b.size[0] && p[1] > b.start[1] && p[1] < b.start[1] + b.size[1])
        throw bad(i, "centre inside the stirrer bar at rest");
    }
  }
  auto store = make_store(snap);
  set_sphere_properties(store, s.material.density);
  return store;
}

void print_summary(std::ostream& out, const RunSummary& s) {
  const std::int64_t steps = s.settle_steps + s.steps;
  const double rate = s.stepping_seconds > 0 ? static_cast<double>(steps) * s.particles / s.stepping_seconds : 0;
  out << "done: " << s.particles << " particles, " << s.settle_steps << " settling + " << s.steps
      << " steps to t = " << s.t_end << " s in " << format_duration(s.wall_seconds) << " ("
      << format_duration(s.stepping_seconds) << " stepping, " << std::setprecision(3) << rate << std::setprecision(6)
      << " particle-steps/s)\n";
  out << "wrote " << s.output << ": " << s.rows << " timeseries rows, " << s.snapshots << " snapshots\n";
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
  const bool from_file = !options_.initial_file.empty();
  PreparedBed bed;
  if (from_file) {
    std::error_code ec;
    if (std::filesystem::equivalent(options_.initial_file, scene_.output.file, ec))
      throw InputError("-o", "the output " + scene_.output.file + " is the --initial file; it would be overwritten");
    bed.particles = read_initial_bed(options_.initial_file, scene_);
    bed.extent = measure_bed(scene_, bed.particles);
    if (log_ && scene_.time.settle > 0 && !options_.settle_only)
      *log_ << "note: --initial: starting from " << options_.initial_file << " as it is (time.settle ignored)\n";
  } else {
    bed = make_initial_bed(scene_);
  }
  const EngineConfig config = make_engine_config(scene_, bed);
  schedule_ = make_schedule(scene_, config.dt, !from_file, options_.settle_only);
  note_rounding(log_, "output.timeseries_interval", scene_.output.timeseries_interval, schedule_.steps_per_row, config.dt);
  note_rounding(log_, "output.snapshot_interval", scene_.output.snapshot_interval, schedule_.steps_per_snapshot, config.dt);
  if (!options_.settle_only) note_rounding(log_, "time.duration", scene_.time.duration, schedule_.total_steps, config.dt);
  sim_ = std::make_unique<Simulation<ExecSpace>>(config, bed.particles);
}

template <class ExecSpace>
RunJob<ExecSpace>::~RunJob() = default;

template <class ExecSpace>
void RunJob<ExecSpace>::advance(std::int64_t n) {
  const auto t0 = std::chrono::steady_clock::now();
  try {
    sim_->advance(n);
  } catch (const EngineError&) {
    // Keep what was produced: every row so far goes to disk before the error is reported.
    if (out_) {
      out_->flush();
      if (log_) *log_ << (terminal_ ? "\n" : "") << "the output " << out_->path() << " holds the run up to the last row\n";
    }
    throw;
  }
  stepping_seconds_ += seconds_since(t0);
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
  Progress progress(log_, terminal_, "settling", scene_.time.settle, schedule_.settle_steps);
  int quiet_checks = 0;
  while (settled_.steps < schedule_.settle_steps) {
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
  settled_.time = sim_->time();
  std::ostringstream note;
  note << (settled_.at_rest ? "at rest" : "settle time over") << ", energy " << settled_.energy << " J (rest below "
       << settled_.threshold << " J)";
  progress.finish(settled_.time, settled_.steps, note.str());
}

template <class ExecSpace>
void RunJob<ExecSpace>::write_row(const ParticleStore<Kokkos::HostSpace>& host) {
  const double t = sim_->time();
  const BedEnergies e = bed_energies(host);
  const double bar_x = sim_->config().has_bar ? sim_->bar_state(t).lo.x : std::numeric_limits<double>::quiet_NaN();
  // The engine's max reduction starts from the lowest double, which it returns when nothing
  // touches; the time series records that as no overlap.
  const double overlap = std::max(0.0, sim_->max_overlap_ratio());
  out_->append_row({t, e.kinetic, e.rotational, overlap, bar_x});
}

template <class ExecSpace>
void RunJob<ExecSpace>::write_snapshot(const ParticleStore<Kokkos::HostSpace>& host) {
  out_->write_snapshot(sim_->time(), host);
  last_snapshot_step_ = sim_->step_count();
  ++snapshots_;
}

template <class ExecSpace>
void RunJob<ExecSpace>::start() {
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
          << schedule_.steps_per_snapshot << " steps; output " << out_->path() << "\n";
  settle();
  sim_->reset_clock(0);
  sim_->set_bar_moving(true);
  const auto host = sim_->host_state();
  write_row(host);
  write_snapshot(host);
  progress_ = std::make_unique<Progress>(log_, terminal_, "running", static_cast<double>(schedule_.total_steps) * schedule_.dt,
                                         schedule_.total_steps);
}

template <class ExecSpace>
bool RunJob<ExecSpace>::done() const {
  return sim_->step_count() >= schedule_.total_steps;
}

template <class ExecSpace>
void RunJob<ExecSpace>::step() {
  const std::int64_t n = std::min(schedule_.steps_per_row, schedule_.total_steps - sim_->step_count());
  if (n <= 0) return;
  advance(n);
  const auto host = sim_->host_state();
  write_row(host);
  if (sim_->step_count() % schedule_.steps_per_snapshot == 0) write_snapshot(host);
  progress_->update(sim_->time(), sim_->step_count());
}

template <class ExecSpace>
RunSummary RunJob<ExecSpace>::finish() {
  if (sim_->step_count() != last_snapshot_step_) write_snapshot(sim_->host_state());
  RunSummary s;
  s.output = out_->path();
  s.rows = out_->row_count();
  s.snapshots = out_->snapshot_count();
  out_->close();
  out_.reset();
  if (progress_ && schedule_.total_steps > 0) progress_->finish(sim_->time(), sim_->step_count());
  s.particles = sim_->device_state().size();
  s.settle_steps = settled_.steps;
  s.steps = sim_->step_count();
  s.t_end = sim_->time();
  s.wall_seconds = seconds_since(started_);
  s.stepping_seconds = stepping_seconds_;
  return s;
}

template <class ExecSpace>
RunSummary RunJob<ExecSpace>::run() {
  start();
  while (!done()) step();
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
  RunSummary summary;
#ifdef KOKKOS_ENABLE_OPENMP
  if (backend == Backend::openmp) {
    RunJob<Kokkos::OpenMP> job(scene, options, log, terminal);
    summary = job.run();
  }
#endif
  if (backend == Backend::serial) {
    RunJob<Kokkos::Serial> job(scene, options, log, terminal);
    summary = job.run();
  }
  print_summary(std::cout, summary);
  return 0;
}

}  // namespace granmix
