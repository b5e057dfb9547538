// `granmix study` (see study_job.hpp).
#include "study/study_job.hpp"

#include "study/plot_script.hpp"
#include "study/process_pool.hpp"

#include <driver/run_job.hpp>
#include <driver/stop_signal.hpp>
#include <io/h5_util.hpp>
#include <io/io_error.hpp>
#include <io/reader.hpp>
#include <scene/scene.hpp>
#include <scene/toml_text.hpp>

#include <toml++/toml.h>

#include <cmath>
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

//! Written to a temporary name and renamed: a marker is either complete or absent.
void write_marker(const std::string& path, const Marker& m) {
  const std::string tmp = path + ".tmp";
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
  std::array<double, 3> y_final{kNaN, kNaN, kNaN}, y_mean{kNaN, kNaN, kNaN};  // small, large, all
};

//! /summary of a finished run; nothing when the file is missing, truncated or has no P_B.
std::optional<RunResult> read_summary(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return std::nullopt;
  try {
    h5::QuietErrors quiet;
    h5::Handle file = h5::open_file(path, H5F_ACC_RDONLY);
    if (!h5::link_exists(file.get(), "summary")) return std::nullopt;
    h5::Handle g = h5::open_group(file.get(), "summary", path);
    if (!h5::attribute_exists(g.get(), "P_B")) return std::nullopt;
    RunResult r;
    r.p_b = h5::read_double_attribute(g.get(), "P_B", path, "/summary");
    r.p_b_x = h5::read_double_attribute(g.get(), "P_B_x", path, "/summary");
    r.p_b_y = h5::read_double_attribute(g.get(), "P_B_y", path, "/summary");
    r.p_b_z = h5::read_double_attribute(g.get(), "P_B_z", path, "/summary");
    r.t1 = h5::read_double_attribute(g.get(), "t1", path, "/summary");
    r.t2 = h5::read_double_attribute(g.get(), "t2", path, "/summary");
    return r;
  } catch (const IoError&) {
    return std::nullopt;
  }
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
  std::optional<RunResult> r = read_summary(path);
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

//! Moves a finished child's files from its .partial folder into place.
void move_into_place(const std::string& partial_dir, const std::string& stem, const std::string& dest_dir) {
  fs::create_directories(dest_dir);
  for (const char* ext : {".h5", ".xdmf"}) {
    const fs::path from = fs::path(partial_dir) / (stem + ext);
    if (fs::exists(from)) fs::rename(from, fs::path(dest_dir) / (stem + ext));
  }
  fs::remove_all(partial_dir);  // the checkpoint: a finished run needs none
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string shell_words(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : " ") + shell_quote(w);
  return out;
}

}  // namespace

StudyPlan plan_study(const StudyOptions& options) {
  StudyPlan plan;
  plan.spec = load_study_file(options.study_file);
  for (const std::string& o : options.overrides) plan.spec.base.push_back(parse_override_text(o));
  const StudySpec& spec = plan.spec;
  if (options.jobs < 1) throw InputError("--jobs", "study error: --jobs must be >= 1");
  if (options.threads_per_job < 1) throw InputError("--threads-per-job", "study error: --threads-per-job must be >= 1");
  plan.out_dir = fs::absolute(options.out_dir.empty() ? "study_" + spec.name : options.out_dir).lexically_normal().string();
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
    p.fingerprint = fingerprint_of(scene + "\nbed " + plan.bed_fingerprint);
    plan.runs.push_back(std::move(p));
  }
  plan.parameter_keys.assign(keys.begin(), keys.end());
  return plan;
}

std::string slurm_script(const StudyPlan& plan, int threads_per_job) {
  const std::string name = plan.spec.name;
  const std::size_t n = plan.runs.size();
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# Slurm job array of the granmix study '" << name << "' (" << plan.spec.file << "), written by\n"
    << "# `granmix study --emit-slurm`: array task i runs the i-th distinct run of the study from the\n"
    << "# settled bed " << plan.out_dir << "/bed.h5.\n"
    << "#\n"
    << "#   bash THIS_FILE          outside Slurm: submits the settle, then this array after it (afterok)\n"
    << "#   bash THIS_FILE settle   only settle the bed (what the first job does)\n"
    << "#   granmix study STUDY -o " << plan.out_dir << "\n"
    << "#                           afterwards: skips every finished run, writes summary.csv and figures\n"
    << "#\n"
    << "# Each task writes into .partial/NAME/, moves NAME.h5 into runs/ when granmix exits 0 and then\n"
    << "# writes runs/NAME.done, the completion marker that `granmix study` checks.\n"
    << "#SBATCH --job-name=granmix-" << name << "\n"
    << "#SBATCH --array=0-" << (n - 1) << "\n"
    << "#SBATCH --cpus-per-task=" << threads_per_job << "\n"
    << "#SBATCH --output=" << plan.out_dir << "/logs/slurm-%A_%a.log\n"
    << "set -euo pipefail\n\n"
    << "GRANMIX=" << shell_quote(plan.granmix) << "\n"
    << "OUT=" << shell_quote(plan.out_dir) << "\n"
    << "THREADS=\"${SLURM_CPUS_PER_TASK:-" << threads_per_job << "}\"\n\n"
    << "# finish NAME FINGERPRINT SECONDS: move the output into place and write its marker.\n"
    << "finish() {\n"
    << "  mkdir -p \"$(dirname \"$4\")\"\n"
    << "  mv \"$OUT/.partial/$1/$1.h5\" \"$4\"\n"
    << "  if [[ -f \"$OUT/.partial/$1/$1.xdmf\" ]]; then mv \"$OUT/.partial/$1/$1.xdmf\" \"${4%.h5}.xdmf\"; fi\n"
    << "  rm -rf \"$OUT/.partial/$1\"\n"
    << "  printf 'fingerprint=%s\\nwall_seconds=%s\\nexit_status=0\\n' \"$2\" \"$3\" > \"${4%.h5}.done.tmp\"\n"
    << "  mv \"${4%.h5}.done.tmp\" \"${4%.h5}.done\"\n"
    << "}\n\n"
    << "settle() {\n"
    << "  rm -rf \"$OUT/.partial/bed\" \"$OUT/bed.done\"\n"
    << "  mkdir -p \"$OUT/.partial/bed\" \"$OUT/logs\"\n"
    << "  SECONDS=0\n"
    << "  \"$GRANMIX\" run " << shell_words(plan.settle_args)
    << " --settle-only -o \"$OUT/.partial/bed/bed.h5\" --threads \"$THREADS\"\n"
    << "  finish bed " << plan.bed_fingerprint << " \"$SECONDS\" \"$OUT/bed.h5\"\n"
    << "}\n\n"
    << "# task NAME FINGERPRINT RUN_ARGS...: one run from the bed.\n"
    << "task() {\n"
    << "  local name=$1 fingerprint=$2\n"
    << "  shift 2\n"
    << "  if [[ ! -f \"$OUT/bed.done\" ]]; then echo \"no settled bed $OUT/bed.h5 (run: bash $0 settle)\" >&2; exit 1; fi\n"
    << "  rm -rf \"$OUT/.partial/$name\" \"$OUT/runs/$name.done\"\n"
    << "  mkdir -p \"$OUT/.partial/$name\"\n"
    << "  SECONDS=0\n"
    << "  \"$GRANMIX\" run \"$@\" --initial \"$OUT/bed.h5\" -o \"$OUT/.partial/$name/$name.h5\" --threads \"$THREADS\"\n"
    << "  finish \"$name\" \"$fingerprint\" \"$SECONDS\" \"$OUT/runs/$name.h5\"\n"
    << "}\n\n"
    << "if [[ \"${1:-}\" == settle ]]; then settle; exit 0; fi\n"
    << "if [[ -z \"${SLURM_ARRAY_TASK_ID:-}\" ]]; then\n"
    << "  mkdir -p \"$OUT/logs\"\n"
    << "  settle_job=$(sbatch --parsable --job-name=granmix-" << name << "-settle --cpus-per-task=" << threads_per_job
    << " --output=\"$OUT/logs/slurm-settle-%j.log\" --wrap=\"bash $(printf %q \"$0\") settle\")\n"
    << "  sbatch --dependency=afterok:\"${settle_job%%;*}\" \"$0\"\n"
    << "  exit 0\n"
    << "fi\n\n"
    << "case \"$SLURM_ARRAY_TASK_ID\" in\n";
  for (std::size_t i = 0; i < n; ++i) {
    const PlannedRun& r = plan.runs[i];
    s << "  " << i << ") task " << shell_quote(r.name) << " " << r.fingerprint << " " << shell_words(r.run_args) << " ;;";
    if (!r.aliases.empty()) {
      s << "  # also:";
      for (const auto& a : r.aliases) s << " " << a;
    }
    s << "\n";
  }
  s << "  *) echo \"no run for array task $SLURM_ARRAY_TASK_ID (0-" << (n - 1) << ")\" >&2; exit 1 ;;\n"
    << "esac\n";
  return s.str();
}

int run_study(const StudyOptions& options, std::ostream& out) {
  const StudyPlan plan = plan_study(options);
  const std::string dir = plan.out_dir;
  if (!options.emit_slurm.empty()) {
    std::ofstream f(options.emit_slurm);
    f << slurm_script(plan, options.threads_per_job);
    if (!f) throw IoError(options.emit_slurm, "cannot write " + options.emit_slurm);
    f.close();
    fs::permissions(options.emit_slurm, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
    out << "wrote " << options.emit_slurm << ": " << plan.runs.size() << " array tasks (0-" << plan.runs.size() - 1
        << ") after one settle job; submit with: bash " << options.emit_slurm << "\n";
    return 0;
  }
  fs::create_directories(dir + "/logs");
  fs::create_directories(dir + "/runs");
  install_stop_handlers();
  struct RemoveHandlers {
    ~RemoveHandlers() { remove_stop_handlers(); }
  } remove_handlers;

  std::size_t aliases = 0;
  for (const auto& r : plan.runs) aliases += r.aliases.size();
  out << "study " << plan.spec.name << ": " << plan.runs.size() << " distinct runs (" << plan.spec.runs.size()
      << " named, " << aliases << " duplicates run once), output in " << dir << "\n";

  // 1. The bed, settled once.
  const std::string bed = dir + "/bed.h5", bed_marker = dir + "/bed.done";
  const auto bed_done = read_marker(bed_marker);
  bool bed_ok = bed_done && bed_done->fingerprint == plan.bed_fingerprint;
  if (bed_ok) {
    try {
      bed_ok = count_snapshots(bed) >= 1;
    } catch (const IoError&) {
      bed_ok = false;
    }
  }
  if (bed_ok) {
    out << "bed: reusing " << bed << "\n";
  } else {
    fs::remove(bed_marker);
    const std::string partial = dir + "/.partial/bed";
    fs::remove_all(partial);
    fs::create_directories(partial);
    Command c{"bed", {plan.granmix, "run"}, dir + "/logs/bed.log"};
    c.argv.insert(c.argv.end(), plan.settle_args.begin(), plan.settle_args.end());
    c.argv.insert(c.argv.end(), {"--settle-only", "-o", partial + "/bed.h5", "--threads",
                                 std::to_string(options.threads_per_job)});
    out << "bed: settling (log " << c.log_file << ")" << std::endl;
    const Outcome o = run_one(c);
    if (o.exit_status != 0) {
      out << "bed: FAILED, exit status " << o.exit_status << "; see " << c.log_file << "\n";
      if (const int sig = stop_signal()) return 128 + sig;
      return o.exit_status == 2 ? 2 : 1;
    }
    move_into_place(partial, "bed", dir);
    write_marker(bed_marker, {plan.bed_fingerprint, o.wall_seconds, 0});
    out << "bed: settled in " << std::fixed << std::setprecision(1) << o.wall_seconds << " s" << std::defaultfloat
        << std::endl;
  }

  // 2. The runs: skip the finished ones, the rest through the pool.
  const std::size_t n = plan.runs.size();
  std::vector<Marker> markers(n);
  std::vector<std::string> state(n, "skipped");
  std::vector<Command> commands;
  std::vector<std::size_t> command_run;
  for (std::size_t i = 0; i < n; ++i) {
    const PlannedRun& r = plan.runs[i];
    const std::string output = dir + "/runs/" + r.name + ".h5", marker = dir + "/runs/" + r.name + ".done";
    const auto m = read_marker(marker);
    if (m && m->fingerprint == r.fingerprint && m->exit_status == 0 && read_summary(output)) {
      markers[i] = *m;
      out << "skip " << r.name << " (finished earlier)\n";
      continue;
    }
    fs::remove(marker);  // whatever is there is stale or incomplete
    fs::remove(output);
    const std::string partial = dir + "/.partial/" + r.name;
    Command c{r.name, {plan.granmix, "run"}, dir + "/logs/" + r.name + ".log"};
    c.argv.insert(c.argv.end(), r.run_args.begin(), r.run_args.end());
    c.argv.insert(c.argv.end(), {"--initial", bed, "-o", partial + "/" + r.name + ".h5", "--threads",
                                 std::to_string(options.threads_per_job)});
    commands.push_back(std::move(c));
    command_run.push_back(i);
  }
  std::size_t started = 0, finished = 0;
  const std::size_t total = commands.size();
  run_pool(
      commands, options.jobs,
      [&](std::size_t k) {
        const std::string partial = dir + "/.partial/" + commands[k].label;
        fs::remove_all(partial);
        fs::create_directories(partial);
        out << "[" << ++started << "/" << total << "] start " << commands[k].label << std::endl;
      },
      [&](std::size_t k, const Outcome& o) {
        const std::size_t i = command_run[k];
        const PlannedRun& r = plan.runs[i];
        const std::string partial = dir + "/.partial/" + r.name;
        markers[i] = {r.fingerprint, o.wall_seconds, o.exit_status};
        bool ok = o.exit_status == 0 && read_summary(partial + "/" + r.name + ".h5").has_value();
        if (ok) {
          move_into_place(partial, r.name, dir + "/runs");
          write_marker(dir + "/runs/" + r.name + ".done", markers[i]);
          state[i] = "ran";
        } else {
          if (o.exit_status == 0) markers[i].exit_status = 1;  // exited 0 but no usable output
          state[i] = "failed";
        }
        out << "[" << ++finished << "/" << total << "] " << (ok ? "done " : "FAILED ") << r.name << " in "
            << std::fixed << std::setprecision(1) << o.wall_seconds << std::defaultfloat << " s, exit status "
            << o.exit_status;
        if (!ok) out << " (log " << commands[k].log_file << ")";
        out << std::endl;
      });
  for (std::size_t i = 0; i < n; ++i)
    if (state[i] == "skipped" && markers[i].fingerprint.empty()) state[i] = "not run";

  // 3. summary.csv: one row per distinct run.
  const std::string csv_path = dir + "/summary.csv";
  {
    std::ofstream csv(csv_path);
    csv << "run,aliases";
    for (const auto& k : plan.parameter_keys) csv << "," << k;
    csv << ",P_B_cm_s,P_B_x_cm_s,P_B_y_cm_s,P_B_z_cm_s,t1,t2,Y_small_final,Y_large_final,Y_all_final,"
           "Y_small_mean,Y_large_mean,Y_all_mean,wall_seconds,exit_status,state\n";
    for (std::size_t i = 0; i < n; ++i) {
      const PlannedRun& r = plan.runs[i];
      const toml::table scene = toml::parse(r.scene_toml);
      std::string alias_list;
      for (const auto& a : r.aliases) alias_list += (alias_list.empty() ? "" : ";") + a;
      csv << csv_cell(r.name) << "," << csv_cell(alias_list);
      for (const auto& k : plan.parameter_keys) csv << "," << csv_cell(value_text(scene, k));
      const std::optional<RunResult> res =
          state[i] == "failed" || state[i] == "not run" ? std::nullopt : read_result(dir + "/runs/" + r.name + ".h5");
      const RunResult v = res.value_or(RunResult{});
      csv << "," << csv_number(v.p_b, 100) << "," << csv_number(v.p_b_x, 100) << "," << csv_number(v.p_b_y, 100) << ","
          << csv_number(v.p_b_z, 100) << "," << csv_number(v.t1) << "," << csv_number(v.t2);
      for (double y : v.y_final) csv << "," << csv_number(y);
      for (double y : v.y_mean) csv << "," << csv_number(y);
      csv << "," << csv_number(markers[i].wall_seconds) << "," << markers[i].exit_status << "," << state[i] << "\n";
    }
    if (!csv) throw IoError(csv_path, "cannot write " + csv_path);
  }
  out << "wrote " << csv_path << "\n";
  if (const int sig = stop_signal()) {
    out << "stopped by signal " << sig << ": run the same command again to finish the study\n";
    return 128 + sig;
  }
  bool all_ok = true;
  for (const auto& st : state) all_ok = all_ok && (st == "ran" || st == "skipped");

  // 4. Figures: the plot script draws what the manifest asks, from the runs that finished.
  if (options.no_figures) return all_ok ? 0 : 1;
  toml::table manifest;
  toml::table runs;
  for (std::size_t i = 0; i < n; ++i) {
    if (state[i] != "ran" && state[i] != "skipped") continue;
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
  {
    std::ofstream m(manifest_path);
    m << manifest << "\n";
    if (!m) throw IoError(manifest_path, "cannot write " + manifest_path);
  }
  int plot_status = 0;
  try {
    plot_status = run_plot_script({"--manifest", manifest_path, "-o", dir + "/figures"});
  } catch (const PlotError& e) {
    out << "figures: " << e.what() << "\n";
    plot_status = 1;
  }
  if (plot_status != 0) out << "figures: the plot script failed (exit status " << plot_status << ")\n";
  return all_ok && plot_status == 0 ? 0 : 1;
}

}  // namespace granmix::study
