// `granmix study` (see study_job.hpp).
#include "study/study_job.hpp"

#include "study/plot_script.hpp"
#include "study/process_pool.hpp"
#include "study/run_claim.hpp"
#include "study/slurm_script.hpp"

#include <io/checkpoint.hpp>
#include <driver/run_job.hpp>
#include <driver/stop_signal.hpp>
#include <io/io_error.hpp>
#include <io/reader.hpp>
#include <io/summary.hpp>
#include <scene/input_error.hpp>
#include <scene/scene.hpp>
#include <scene/toml_text.hpp>

#include <toml++/toml.h>

#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>

namespace granmix::study {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

//! The bed's name among the claims and attempt folders: a run name cannot start with '.'.
constexpr const char* kBedClaim = ".bed";

//! How a run starts from the bed, part of its fingerprint: a run finished by a granmix that
//! started from the bed's last snapshot without contact history is redone.
constexpr const char* kRunStart =
    "--initial-checkpoint bed.checkpoint.h5 (with contact history; re-settled when the forces at rest differ)";

//! FNV-1a, 64 bit: a stable fingerprint of a text (not for security, only to notice change).
std::string fingerprint_of(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string self_executable() {
  std::error_code ec;
  const auto p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the granmix binary (/proc/self/exe)");
  return p.string();
}

std::vector<std::string> texts(const std::vector<Override>& overrides) {
  std::vector<std::string> out;
  for (const auto& o : overrides) out.push_back(o.text());
  return out;
}

//! The scene a child will run, resolved here so that a bad override stops the study before any work.
Scene resolve(const StudySpec& spec, const std::vector<std::string>& overrides, bool settle_only) {
  RunOptions o;
  o.scene_file = spec.scene_file;
  o.overrides = overrides;
  o.settle_only = settle_only;
  return resolve_scene(o);
}

std::string canonical_scene(Scene s) {
  s.output.file = "-";  // where a run writes is not part of what it computes
  return to_toml(s);
}

std::vector<std::string> run_arguments(const StudySpec& spec, const std::vector<std::string>& overrides) {
  std::vector<std::string> args;
  if (!spec.scene_file.empty()) args.push_back(spec.scene_file);
  for (const auto& o : overrides) args.insert(args.end(), {"--set", o});
  return args;
}

//! A scene value as a table cell: strings without quotes.
std::string value_text(const toml::table& scene, const std::string& key) {
  const toml::node_view<const toml::node> n = scene.at_path(key);
  if (!n) return "";
  if (const auto* s = n.as_string()) return s->get();
  return scene_detail::show(*n.node());
}

// --- markers and results ---------------------------------------------------------------

struct Marker {
  std::string fingerprint;
  double wall_seconds = kNaN;
  int exit_status = -1;
};

std::optional<Marker> read_marker(const std::string& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  Marker m;
  std::string line;
  while (std::getline(in, line)) {
    const auto eq = line.find('=');
    if (eq == std::string::npos) continue;
    const std::string k = line.substr(0, eq), v = line.substr(eq + 1);
    try {
      if (k == "fingerprint") m.fingerprint = v;
      if (k == "wall_seconds") m.wall_seconds = std::stod(v);
      if (k == "exit_status") m.exit_status = std::stoi(v);
    } catch (const std::exception&) {
      return std::nullopt;  // a damaged marker: the run is redone
    }
  }
  return m;
}

//! Written to a temporary name of this attempt and renamed: a marker is either complete or
//! absent, whoever else writes one.
void write_marker(const std::string& path, const Marker& m) {
  const std::string tmp = path + "." + attempt_id() + ".tmp";
  {
    std::ofstream out(tmp);
    out << "fingerprint=" << m.fingerprint << "\n"
        << "wall_seconds=" << std::setprecision(6) << m.wall_seconds << "\n"
        << "exit_status=" << m.exit_status << "\n";
    if (!out) throw IoError(tmp, "cannot write " + tmp);
  }
  fs::rename(tmp, path);
}

struct RunResult {
  double p_b = kNaN, p_b_x = kNaN, p_b_y = kNaN, p_b_z = kNaN, t1 = kNaN, t2 = kNaN;
  double p_b_without_stroke_ends = kNaN;  //!< with analysis.exclude_stroke_ends > 0 (NaN otherwise)
  std::array<double, 3> y_final{kNaN, kNaN, kNaN}, y_mean{kNaN, kNaN, kNaN};  // small, large, all
};

//! /summary of a finished run; nothing when the file is missing, truncated or has no P_B.
std::optional<RunResult> read_run_result(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return std::nullopt;
  const auto v =
      granmix::read_summary(path, {"P_B", "P_B_x", "P_B_y", "P_B_z", "t1", "t2"}, {"P_B_without_stroke_ends"});
  if (!v) return std::nullopt;
  RunResult r;
  r.p_b = (*v)[0];
  r.p_b_x = (*v)[1];
  r.p_b_y = (*v)[2];
  r.p_b_z = (*v)[3];
  r.t1 = (*v)[4];
  r.t2 = (*v)[5];
  r.p_b_without_stroke_ends = (*v)[6];
  return r;
}

//! Time mean of v over [t1, t2] (trapezoid rule over the rows inside), as P_B's window.
double window_mean(const std::vector<double>& t, const std::vector<double>& v, double t1, double t2) {
  double area = 0, span = 0;
  for (std::size_t i = 1; i < t.size() && i < v.size(); ++i) {
    if (t[i - 1] < t1 || t[i] > t2) continue;
    area += 0.5 * (v[i] + v[i - 1]) * (t[i] - t[i - 1]);
    span += t[i] - t[i - 1];
  }
  return span > 0 ? area / span : kNaN;
}

std::optional<RunResult> read_result(const std::string& path) {
  std::optional<RunResult> r = read_run_result(path);
  if (!r) return r;
  try {
    const std::vector<double> t = read_timeseries(path, "t");
    const char* columns[3] = {"Y_small", "Y_large", "Y_all"};
    for (int c = 0; c < 3; ++c) {
      const std::vector<double> y = read_timeseries(path, columns[c]);
      if (!y.empty()) r->y_final[c] = y.back();
      r->y_mean[c] = window_mean(t, y, r->t1, r->t2);
    }
  } catch (const IoError&) {
    return std::nullopt;
  }
  return r;
}

std::string csv_number(double x, double scale = 1) {
  if (!std::isfinite(x)) return "";
  std::ostringstream s;
  s << std::setprecision(8) << x * scale;
  return s.str();
}

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

//! Moves a finished child's files from its attempt folder into place (by rename: each file
//! is there whole or not at all).
void move_into_place(const std::string& attempt_dir, const std::string& stem, const std::string& dest_dir,
                     bool with_checkpoint = false) {
  fs::create_directories(dest_dir);
  for (const char* ext : {".h5", ".xdmf", ".checkpoint.h5"}) {
    if (!with_checkpoint && std::string(ext) == ".checkpoint.h5") continue;
    const fs::path from = fs::path(attempt_dir) / (stem + ext);
    if (fs::exists(from)) fs::rename(from, fs::path(dest_dir) / (stem + ext));
  }
}

//! Writes a text file by a temporary name of this attempt and a rename: a reader (another
//! collect, the user) never sees half of it.
void write_whole_file(const std::string& path, const std::string& text) {
  const std::string tmp = path + "." + attempt_id() + ".tmp";
  {
    std::ofstream f(tmp);
    f << text;
    if (!f) throw IoError(path, "cannot write " + tmp);
  }
  fs::rename(tmp, path);
}

}  // namespace

StudyPlan plan_study(const StudyOptions& options) {
  StudyPlan plan;
  plan.spec = load_study_file(options.study_file);
  for (const std::string& o : options.overrides) plan.spec.base.push_back(parse_override_text(o));
  for (const std::string& o : options.slurm) set_slurm_setting_text(plan.spec.slurm, o);
  const int modes = !options.emit_slurm.empty() + options.settle_only + !options.only.empty() + options.collect_only +
                    options.print_unfinished;
  if (modes > 1)
    throw InputError("--collect-only",
                     "study error: --emit-slurm, --settle-only, --only, --collect-only and "
                     "--print-unfinished exclude each other; give one of them");
  const StudySpec& spec = plan.spec;
  if (options.jobs < 1) throw InputError("--jobs", "study error: --jobs must be >= 1");
  if (options.threads_per_job < 1) throw InputError("--threads-per-job", "study error: --threads-per-job must be >= 1");
  plan.out_dir =
      fs::absolute(options.out_dir.empty() ? "study_" + spec.name : options.out_dir).lexically_normal().string();
  plan.granmix = self_executable();

  std::vector<std::string> settle_overrides = texts(spec.base);
  for (const auto& o : spec.settle) settle_overrides.push_back(o.text());
  const Scene bed_scene = resolve(spec, settle_overrides, true);
  if (!(bed_scene.time.settle > 0))
    throw InputError("time.settle", "study error: time.settle = " + scene_detail::format_double(bed_scene.time.settle) +
                                        ": the study settles one bed; give time.settle > 0 (in [settle] set)");
  plan.settle_args = run_arguments(spec, settle_overrides);
  plan.bed_fingerprint = fingerprint_of(canonical_scene(bed_scene));

  std::map<std::string, std::size_t> by_scene;  // canonical scene -> index into plan.runs
  std::set<std::string> keys;
  for (const RunSpec& run : spec.runs) {
    std::vector<std::string> overrides = texts(spec.base);
    for (const auto& o : run.overrides) {
      overrides.push_back(o.text());
      keys.insert(o.key);
    }
    const std::string scene = canonical_scene(resolve(spec, overrides, false));
    const auto found = by_scene.find(scene);
    if (found != by_scene.end()) {
      plan.runs[found->second].aliases.push_back(run.name);
      continue;
    }
    by_scene[scene] = plan.runs.size();
    PlannedRun p;
    p.name = run.name;
    p.run_args = run_arguments(spec, overrides);
    p.scene_toml = scene;
    p.fingerprint = fingerprint_of(scene + "\nbed " + plan.bed_fingerprint + "\n" + kRunStart);
    plan.runs.push_back(std::move(p));
  }
  plan.parameter_keys.assign(keys.begin(), keys.end());
  return plan;
}

namespace {

//! What a study folder holds for one plan, and the work on it shared by every mode.
class StudyFolder {
 public:
  explicit StudyFolder(const StudyPlan& plan) : plan_(plan), dir_(plan.out_dir) {}

  std::string bed() const { return dir_ + "/bed.h5"; }
  //! The settled bed's full state with its contact history: what every run starts from.
  std::string bed_checkpoint() const { return dir_ + "/bed.checkpoint.h5"; }
  std::string output(const PlannedRun& r) const { return dir_ + "/runs/" + r.name + ".h5"; }
  std::string done_marker(const PlannedRun& r) const { return dir_ + "/runs/" + r.name + ".done"; }
  std::string failed_marker(const PlannedRun& r) const { return dir_ + "/runs/" + r.name + ".failed"; }
  std::string log(const std::string& name) const { return dir_ + "/logs/" + name + ".log"; }
  //! This attempt's folder for NAME (the bed: kBedClaim).
  std::string attempt_dir(const std::string& name) const { return dir_ + "/.partial/" + name + "/" + attempt_id(); }

  bool bed_finished() const {
    const auto m = read_marker(dir_ + "/bed.done");
    if (!m || m->fingerprint != plan_.bed_fingerprint) return false;
    try {
      return count_snapshots(bed()) >= 1 && read_checkpoint_header(bed_checkpoint()).step == 0;
    } catch (const IoError&) {
      return false;
    }
  }

  //! The marker of a run finished with this plan's scene and a usable output; nothing else.
  std::optional<Marker> finished(const PlannedRun& r) const {
    const auto m = read_marker(done_marker(r));
    if (m && m->fingerprint == r.fingerprint && m->exit_status == 0 && read_run_result(output(r))) return m;
    return std::nullopt;
  }

  //! The marker of the last attempt at this plan's run, when it failed.
  std::optional<Marker> failed(const PlannedRun& r) const {
    const auto m = read_marker(failed_marker(r));
    if (m && m->fingerprint == r.fingerprint) return m;
    return std::nullopt;
  }

  //! Before an attempt, with the claim held: what the run left earlier is stale (the attempt
  //! folders of killed attempts too, unless the claim could not be checked: then another
  //! attempt may be writing in its own).
  void clear_for_attempt(const std::string& name, const RunClaim& claim) const {
    if (claim.state() == RunClaim::State::held) fs::remove_all(dir_ + "/.partial/" + name);
    fs::remove_all(attempt_dir(name));
    fs::create_directories(attempt_dir(name));
  }

  void finish_attempt(const std::string& name, const RunClaim& claim) const {
    fs::remove_all(claim.state() == RunClaim::State::held ? dir_ + "/.partial/" + name : attempt_dir(name));
    std::error_code ec;
    fs::remove(dir_ + "/.partial", ec);  // only when empty
  }

 private:
  const StudyPlan& plan_;
  std::string dir_;
};

//! The index of --only's run in plan.runs (a name or an alias); InputError naming the runs.
std::size_t run_index(const StudyPlan& plan, const std::string& name) {
  std::string names;
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    if (plan.runs[i].name == name) return i;
    for (const auto& a : plan.runs[i].aliases)
      if (a == name) return i;
    names += (names.empty() ? "" : ", ") + plan.runs[i].name;
  }
  throw InputError("--only",
                   "study error: --only '" + name + "': not a run of this study (distinct runs: " + names + ")");
}

//! Settles the bed unless it is settled. 0: the bed is there; else the exit status to return.
int ensure_bed(const StudyPlan& plan, const StudyOptions& options, const StudyFolder& folder, std::ostream& out) {
  if (folder.bed_finished()) {
    out << "bed: reusing " << folder.bed() << "\n";
    return 0;
  }
  if (!options.only.empty()) {
    out << "bed: no settled bed " << folder.bed()
        << " (settle it first: the Slurm script's settle job, or granmix study " << plan.spec.file << " -o "
        << plan.out_dir << " --settle-only)\n";
    return 1;
  }
  const RunClaim claim(plan.out_dir, kBedClaim);
  if (!claim.granted()) {
    out << "bed: another process is settling it now (" << folder.log("bed")
        << "); run this again when it has finished\n";
    return 1;
  }
  if (folder.bed_finished()) {  // settled by that other process while this one planned
    out << "bed: reusing " << folder.bed() << "\n";
    return 0;
  }
  fs::remove(plan.out_dir + "/bed.done");
  folder.clear_for_attempt(kBedClaim, claim);
  const std::string attempt = folder.attempt_dir(kBedClaim);
  Command c{"bed", {plan.granmix, "run"}, folder.log("bed")};
  c.argv.insert(c.argv.end(), plan.settle_args.begin(), plan.settle_args.end());
  c.argv.insert(c.argv.end(),
                {"--settle-only", "-o", attempt + "/bed.h5", "--threads", std::to_string(options.threads_per_job)});
  out << "bed: settling (log " << c.log_file << ")" << std::endl;
  const Outcome o = run_one(c);
  if (o.exit_status != 0) {
    out << "bed: FAILED, exit status " << o.exit_status << "; see " << c.log_file << "\n";
    if (const int sig = stop_signal()) return 128 + sig;
    return o.exit_status == 2 ? 2 : 1;
  }
  move_into_place(attempt, "bed", plan.out_dir, true);
  folder.finish_attempt(kBedClaim, claim);
  write_marker(plan.out_dir + "/bed.done", {plan.bed_fingerprint, o.wall_seconds, 0});
  out << "bed: settled in " << std::fixed << std::setprecision(1) << o.wall_seconds << " s" << std::defaultfloat
      << std::endl;
  return 0;
}

//! Each run's state as summary.csv says it: ran, skipped (finished before), failed, not run,
//! running (claimed by another process now), and its marker.
struct RunStates {
  std::vector<std::string> state;
  std::vector<Marker> marker;
};

//! The states from what is on disk, nothing run (--collect-only).
RunStates states_on_disk(const StudyPlan& plan, const StudyFolder& folder) {
  RunStates s;
  for (const PlannedRun& r : plan.runs) {
    if (const auto m = folder.finished(r)) {
      s.state.push_back("skipped");
      s.marker.push_back(*m);
    } else if (claimed_elsewhere(plan.out_dir, r.name)) {
      s.state.push_back("running");
      s.marker.push_back({});
    } else if (const auto f = folder.failed(r)) {
      s.state.push_back("failed");
      s.marker.push_back(*f);
    } else {
      s.state.push_back("not run");
      s.marker.push_back({});
    }
  }
  return s;
}

bool is_finished(const std::string& state) { return state == "ran" || state == "skipped"; }

//! Runs the runs with the given indices that are not finished and not claimed elsewhere, up
//! to --jobs at a time; the states of the others stay as given.
void run_runs(const StudyPlan& plan, const StudyOptions& options, const StudyFolder& folder,
              const std::vector<std::size_t>& selected, RunStates& states, std::ostream& out) {
  std::vector<Command> commands;
  std::vector<std::size_t> command_run;
  std::vector<RunClaim> claims;  // held until every child has ended
  for (const std::size_t i : selected) {
    const PlannedRun& r = plan.runs[i];
    if (const auto m = folder.finished(r)) {
      states.state[i] = "skipped";
      states.marker[i] = *m;
      out << "skip " << r.name << " (finished earlier)\n";
      continue;
    }
    RunClaim claim(plan.out_dir, r.name);
    if (!claim.granted()) {
      states.state[i] = "running";
      out << "leave " << r.name << " (another process is running it now)\n";
      continue;
    }
    if (const auto m = folder.finished(r)) {  // finished by that other process meanwhile
      states.state[i] = "skipped";
      states.marker[i] = *m;
      out << "skip " << r.name << " (finished earlier)\n";
      continue;
    }
    fs::remove(folder.done_marker(r));  // whatever is there is stale or incomplete
    fs::remove(folder.output(r));
    const std::string attempt = folder.attempt_dir(r.name);
    Command c{r.name, {plan.granmix, "run"}, folder.log(r.name)};
    c.argv.insert(c.argv.end(), r.run_args.begin(), r.run_args.end());
    c.argv.insert(c.argv.end(), {"--initial-checkpoint", folder.bed_checkpoint(), "-o", attempt + "/" + r.name + ".h5",
                                 "--threads", std::to_string(options.threads_per_job)});
    commands.push_back(std::move(c));
    command_run.push_back(i);
    claims.push_back(std::move(claim));
  }
  std::size_t started = 0, finished = 0;
  const std::size_t total = commands.size();
  run_pool(
      commands, options.jobs,
      [&](std::size_t k) {
        folder.clear_for_attempt(commands[k].label, claims[k]);
        out << "[" << ++started << "/" << total << "] start " << commands[k].label << std::endl;
      },
      [&](std::size_t k, const Outcome& o) {
        const std::size_t i = command_run[k];
        const PlannedRun& r = plan.runs[i];
        const std::string attempt = folder.attempt_dir(r.name);
        Marker m{r.fingerprint, o.wall_seconds, o.exit_status};
        // The same check as a later skip: exit 0 is not enough, the file must have P_B.
        const bool ok = o.exit_status == 0 && read_run_result(attempt + "/" + r.name + ".h5").has_value();
        if (ok) {
          fs::remove(folder.failed_marker(r));
          move_into_place(attempt, r.name, plan.out_dir + "/runs");
          folder.finish_attempt(r.name, claims[k]);
          write_marker(folder.done_marker(r), m);
          states.state[i] = "ran";
        } else {
          if (o.exit_status == 0) m.exit_status = 1;  // exited 0 but no usable output
          // Stopped runs too: under Slurm a SIGTERM is the time limit or scancel, worth naming.
          write_marker(folder.failed_marker(r), m);
          states.state[i] = "failed";
        }
        states.marker[i] = m;
        out << "[" << ++finished << "/" << total << "] " << (ok ? "done " : "FAILED ") << r.name << " in " << std::fixed
            << std::setprecision(1) << o.wall_seconds << std::defaultfloat << " s, exit status " << o.exit_status;
        if (!ok) out << " (log " << commands[k].log_file << ")";
        out << std::endl;
      });
  for (std::size_t k = 0; k < commands.size(); ++k)  // never started: stopped first
    if (states.state[command_run[k]].empty()) states.state[command_run[k]] = "not run";
}

void write_summary_csv(const StudyPlan& plan, const RunStates& states, const std::string& csv_path) {
  std::ostringstream csv;
  csv << "run,aliases";
  for (const auto& k : plan.parameter_keys) csv << "," << k;
  csv << ",P_B_cm_s,P_B_x_cm_s,P_B_y_cm_s,P_B_z_cm_s,t1,t2,Y_small_final,Y_large_final,Y_all_final,"
         "Y_small_mean,Y_large_mean,Y_all_mean,P_B_without_stroke_ends_cm_s,wall_seconds,exit_status,state\n";
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    const PlannedRun& r = plan.runs[i];
    const toml::table scene = toml::parse(r.scene_toml);
    std::string alias_list;
    for (const auto& a : r.aliases) alias_list += (alias_list.empty() ? "" : ";") + a;
    csv << csv_cell(r.name) << "," << csv_cell(alias_list);
    for (const auto& k : plan.parameter_keys) csv << "," << csv_cell(value_text(scene, k));
    const std::optional<RunResult> res =
        is_finished(states.state[i]) ? read_result(plan.out_dir + "/runs/" + r.name + ".h5") : std::nullopt;
    const RunResult v = res.value_or(RunResult{});
    csv << "," << csv_number(v.p_b, 100) << "," << csv_number(v.p_b_x, 100) << "," << csv_number(v.p_b_y, 100) << ","
        << csv_number(v.p_b_z, 100) << "," << csv_number(v.t1) << "," << csv_number(v.t2);
    for (double y : v.y_final) csv << "," << csv_number(y);
    for (double y : v.y_mean) csv << "," << csv_number(y);
    csv << "," << csv_number(v.p_b_without_stroke_ends, 100);
    csv << "," << csv_number(states.marker[i].wall_seconds) << "," << states.marker[i].exit_status << ","
        << states.state[i] << "\n";
  }
  write_whole_file(csv_path, csv.str());
}

//! The plot script on the finished runs; its exit status (1 when it cannot start).
int draw_figures(const StudyPlan& plan, const RunStates& states, const std::string& csv_path, std::ostream& out) {
  const std::string dir = plan.out_dir;
  toml::table manifest;
  toml::table runs;
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    if (!is_finished(states.state[i])) continue;
    const std::string file = dir + "/runs/" + plan.runs[i].name + ".h5";
    runs.insert(plan.runs[i].name, file);
    for (const auto& a : plan.runs[i].aliases) runs.insert(a, file);
  }
  manifest.insert("study", plan.spec.name);
  manifest.insert("summary", csv_path);
  manifest.insert("runs", std::move(runs));
  toml::array figures;
  for (const FigureSpec& f : plan.spec.figures) {
    toml::table t;
    t.insert("name", f.name);
    t.insert("kind", f.kind);
    if (!f.title.empty()) t.insert("title", f.title);
    toml::array names;
    for (const auto& r : f.runs) names.push_back(r);
    t.insert("runs", std::move(names));
    if (!f.columns.empty()) {
      toml::array c;
      for (const auto& x : f.columns) c.push_back(x);
      t.insert("columns", std::move(c));
    }
    if (!f.x.empty()) t.insert("x", f.x);
    if (!f.row_key.empty()) t.insert("row_key", f.row_key);
    if (!f.column_key.empty()) t.insert("column_key", f.column_key);
    if (!f.times.empty()) {
      toml::array times;
      for (double x : f.times) times.push_back(x);
      t.insert("times", std::move(times));
    }
    figures.push_back(std::move(t));
  }
  manifest.insert("figure", std::move(figures));
  const std::string manifest_path = dir + "/figures.toml";
  std::ostringstream text;
  text << manifest << "\n";
  write_whole_file(manifest_path, text.str());
  int plot_status = 0;
  try {
    plot_status = run_plot_script({"--manifest", manifest_path, "-o", dir + "/figures"});
  } catch (const PlotError& e) {
    out << "figures: " << e.what() << "\n";
    plot_status = 1;
  }
  if (plot_status != 0) out << "figures: the plot script failed (exit status " << plot_status << ")\n";
  return plot_status;
}

//! The unfinished runs, each with why, and their array indices (what a resubmission runs).
void report_unfinished(const StudyPlan& plan, const StudyFolder& folder, const RunStates& states, std::ostream& out) {
  std::string indices;
  std::size_t count = 0;
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    if (is_finished(states.state[i])) continue;
    ++count;
    const std::string& st = states.state[i];
    out << "unfinished " << plan.runs[i].name << ": " << st;
    if (st == "failed") {
      const int status = states.marker[i].exit_status;
      out << ", exit status " << status;
      if (status == 128 + SIGTERM) out << " (SIGTERM: under Slurm, the time limit or scancel)";
      if (status == 128 + SIGINT) out << " (SIGINT)";
      out << ", log " << folder.log(plan.runs[i].name);
    }
    out << "\n";
    if (st != "running") indices += (indices.empty() ? "" : ",") + std::to_string(i);
  }
  if (count == 0) return;
  out << count << " of " << plan.runs.size() << " runs unfinished";
  if (!indices.empty())
    out << "; to run them: granmix study again, or the Slurm script again (array tasks " << indices << ")";
  out << "\n";
}

}  // namespace

std::string plan_runs_fingerprint(const StudyPlan& plan) {
  std::string names;
  for (const PlannedRun& r : plan.runs) names += r.name + "\n";
  return fingerprint_of(names);
}

int run_study(const StudyOptions& options, std::ostream& out) {
  const StudyPlan plan = plan_study(options);
  const std::string dir = plan.out_dir;
  const StudyFolder folder(plan);
  const std::size_t n = plan.runs.size();
  if (!options.emit_slurm.empty()) {
    // The log folder exists before anything is submitted: Slurm does not start a job whose
    // --output folder is missing (the submit step makes it too).
    fs::create_directories(dir + "/logs/slurm");
    std::ofstream f(options.emit_slurm);
    f << slurm_script(plan, options);
    if (!f) throw IoError(options.emit_slurm, "cannot write " + options.emit_slurm);
    f.close();
    fs::permissions(options.emit_slurm, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
    out << "wrote " << options.emit_slurm << ": a settle job, an array of " << n << " tasks (0-" << n - 1
        << ") and a collect job; submit with: bash " << options.emit_slurm << " (or sbatch " << options.emit_slurm
        << ")\n";
    return 0;
  }
  if (options.print_unfinished) {
    std::string indices;
    // A run another process is working on now (a task of an array still running) is its.
    for (std::size_t i = 0; i < n; ++i)
      if (!folder.finished(plan.runs[i]) && !claimed_elsewhere(dir, plan.runs[i].name))
        indices += (indices.empty() ? "" : ",") + std::to_string(i);
    out << (folder.bed_finished() ? "settled" : "settle") << "\n"
        << indices << "\nruns " << plan_runs_fingerprint(plan) << "\n";
    return 0;
  }
  const bool only = !options.only.empty();  // one run, a Slurm array task
  const std::size_t only_index = only ? run_index(plan, options.only) : 0;

  std::size_t aliases = 0;
  for (const auto& r : plan.runs) aliases += r.aliases.size();
  out << "study " << plan.spec.name << ": " << n << " distinct runs (" << plan.spec.runs.size() << " named, " << aliases
      << " duplicates run once), output in " << dir << "\n";

  RunStates states{std::vector<std::string>(n), std::vector<Marker>(n)};
  if (options.collect_only) {
    fs::create_directories(dir);  // where summary.csv goes, even before anything ran
    if (!folder.bed_finished()) out << "bed: not settled (see " << folder.log("bed") << ")\n";
    states = states_on_disk(plan, folder);
  } else {
    fs::create_directories(dir + "/logs");
    fs::create_directories(dir + "/runs");
    install_stop_handlers();
    struct RemoveHandlers {
      ~RemoveHandlers() { remove_stop_handlers(); }
    } remove_handlers;

    if (const int bed_status = ensure_bed(plan, options, folder, out)) return bed_status;
    if (options.settle_only) return 0;

    std::vector<std::size_t> selected;
    for (std::size_t i = 0; i < n; ++i)
      if (!only || only_index == i) selected.push_back(i);
    run_runs(plan, options, folder, selected, states, out);
    for (std::size_t i = 0; i < n; ++i)
      if (states.state[i].empty()) states.state[i] = "not run";
    if (const int sig = stop_signal()) {
      if (!only) write_summary_csv(plan, states, dir + "/summary.csv");
      out << "stopped by signal " << sig << ": run the same command again to finish the study\n";
      return 128 + sig;
    }
    if (only) return is_finished(states.state[only_index]) ? 0 : 1;
  }

  const std::string csv_path = dir + "/summary.csv";
  write_summary_csv(plan, states, csv_path);
  out << "wrote " << csv_path << "\n";
  report_unfinished(plan, folder, states, out);
  bool all_ok = true;
  for (const auto& st : states.state) all_ok = all_ok && is_finished(st);
  if (options.no_figures) return all_ok ? 0 : 1;
  const int plot_status = draw_figures(plan, states, csv_path, out);
  return all_ok && plot_status == 0 ? 0 : 1;
}

}  // namespace granmix::study
