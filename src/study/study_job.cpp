// `granmix study` (see study_job.hpp).
#include "study/study_job.hpp"

#include "study/figure_manifest.hpp"
#include "study/plot_script.hpp"
#include "study/process_pool.hpp"
#include "study/run_attempt.hpp"
#include "study/run_claim.hpp"
#include "study/run_state.hpp"
#include "study/slurm_script.hpp"
#include "study/study_folder.hpp"
#include "study/summary_table.hpp"
#include "study/unfinished_report.hpp"

#include <driver/exit_status.hpp>
#include <driver/stop_signal.hpp>
#include <io/io_error.hpp>
#include <io/results_copy.hpp>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <iomanip>

namespace granmix::study {

namespace fs = std::filesystem;

namespace {

//! Settles the bed unless it is settled. 0: the bed is there; else the exit status to return.
int ensure_bed(const StudyPlan& plan, const StudyOptions& options, const StudyFolder& folder, std::ostream& out) {
  if (folder.bed_fingerprint()) {
    out << "bed: reusing " << folder.bed() << "\n";
    return kExitOk;
  }
  if (!options.only.empty()) {
    out << "bed: no settled bed " << folder.bed()
        << " (settle it first: the Slurm script's settle job, or granmix study " << plan.spec.file << " -o "
        << plan.out_dir << " --settle-only)\n";
    return kExitError;
  }
  const RunClaim claim(plan.out_dir, kBedClaim);
  if (!claim.granted()) {
    out << "bed: another process is settling it now (" << folder.log("bed")
        << "); run this again when it has finished\n";
    return kExitError;
  }
  if (folder.bed_fingerprint()) {  // settled by that other process while this one planned
    out << "bed: reusing " << folder.bed() << "\n";
    return kExitOk;
  }
  folder.clear_work(kBedClaim, claim);
  const std::string work = folder.work_dir(kBedClaim, claim);
  Command c{"bed", {plan.granmix, "run"}, folder.log("bed")};
  c.argv.insert(c.argv.end(), plan.settle_args.begin(), plan.settle_args.end());
  c.argv.insert(c.argv.end(),
                {"--settle-only", "-o", work + "/bed.h5", "--threads", std::to_string(options.threads_per_job)});
  out << "bed: settling (log " << c.log_file << ")" << std::endl;
  const Outcome o = run_one(c);
  if (o.exit_status != 0) {
    out << "bed: FAILED, exit status " << o.exit_status << "; see " << c.log_file << "\n";
    if (const int sig = stop_signal()) return 128 + sig;
    return o.exit_status == kExitBadInput ? kExitBadInput : kExitError;
  }
  Marker m;
  m.fingerprint = settled_state_fingerprint(work + "/bed.h5");
  m.wall_seconds = o.wall_seconds;
  m.exit_status = 0;
  // The old marker goes first: a bed.h5 beside a stale marker would pass for this bed.
  std::error_code ec;
  fs::remove(folder.bed_marker(), ec);
  for (const char* ext : {".h5", ".xdmf", ".checkpoint.h5"}) {
    const fs::path from = fs::path(work) / (std::string("bed") + ext);
    if (fs::exists(from)) fs::rename(from, fs::path(plan.out_dir) / (std::string("bed") + ext));
  }
  write_marker(folder.bed_marker(), m);
  folder.remove_work(kBedClaim, claim);
  out << "bed: settled in " << std::fixed << std::setprecision(1) << o.wall_seconds << " s" << std::defaultfloat
      << std::endl;
  return kExitOk;
}

//! Each run's state from what is on disk, nothing run (--collect-only, and before running).
std::vector<RunStatus> states_on_disk(const StudyPlan& plan, const StudyFolder& folder) {
  std::vector<RunStatus> s(plan.runs.size());
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    if (const auto m = folder.finished(i)) {
      s[i] = {RunState::skipped, *m};
    } else if (claimed_elsewhere(plan.out_dir, plan.runs[i].name)) {
      s[i].state = RunState::running;
    } else if (const auto f = folder.failed(i)) {
      s[i] = {RunState::failed, *f};
    } else if (plan.runs[i].continues && !folder.finished(*plan.runs[i].continues)) {
      s[i].state = RunState::waiting;
    }
  }
  return s;
}

//! Whether run i's last attempt ended with its simulation failing, for the run as planned now
//! (its fingerprint: scene, bed and, for a continuation, its base's): the same run fails the
//! same way again (the engine is deterministic), so it is not retried unasked. A run whose scene,
//! bed or base changed since is another run: it is tried.
//! bed: the settled bed's fingerprint (none: not settled, and nothing is kept).
bool fails_again(const StudyPlan& plan, const std::optional<std::string>& bed, std::size_t i, const RunStatus& s) {
  if (s.state != RunState::failed || s.marker.exit_status != kExitSimulationFailed) return false;
  return bed && s.marker.fingerprint == run_fingerprint(plan, plan.runs[i], *bed);
}

//! Whether run i waits, directly or through its base's base, for a run that fails_again.
bool waits_for_a_failed_run(const StudyPlan& plan, const std::optional<std::string>& bed, std::size_t i,
                            const std::vector<RunStatus>& status) {
  for (auto base = plan.runs[i].continues; base; base = plan.runs[*base].continues)
    if (fails_again(plan, bed, *base, status[*base])) return true;
  return false;
}

//! Runs the selected runs that are neither finished nor claimed elsewhere, up to --jobs at a
//! time, resuming each from its own checkpoint where it has one. A continuation starts from
//! its base's end: first of all when its base has finished already (it is the longest run),
//! else after the runs from the bed.
void run_runs(const StudyPlan& plan, const StudyOptions& options, const StudyFolder& folder,
              const std::string& bed_fingerprint, const std::vector<std::size_t>& selected,
              std::vector<RunStatus>& status, std::ostream& out) {
  std::vector<std::size_t> now, later;
  for (const bool continuation : {true, false})
    for (const std::size_t i : selected) {
      const PlannedRun& r = plan.runs[i];
      if (r.continues.has_value() != continuation) continue;
      (!r.continues || folder.finished(*r.continues) ? now : later).push_back(i);
    }
  for (const std::vector<std::size_t>* pass : {&now, &later}) {
    if (stop_signal()) return;
    std::vector<Command> commands;
    std::vector<std::size_t> command_run;
    std::vector<RunClaim> claims;  // held until every child has ended
    std::vector<Attempt> attempts;
    for (const std::size_t i : *pass) {
      const PlannedRun& r = plan.runs[i];
      if (const auto m = folder.finished(i)) {
        status[i] = {RunState::skipped, *m};
        out << "skip " << r.name << " (finished earlier)\n";
        continue;
      }
      RunClaim claim(plan.out_dir, r.name);
      if (!claim.granted()) {
        status[i].state = RunState::running;
        out << "leave " << r.name << " (another process is running it now)\n";
        continue;
      }
      if (const auto m = folder.finished(i)) {  // finished by that other process meanwhile
        status[i] = {RunState::skipped, *m};
        out << "skip " << r.name << " (finished earlier)\n";
        continue;
      }
      Attempt a = prepare_attempt(plan, folder, i, claim, bed_fingerprint, options.threads_per_job);
      if (!a.note.empty()) out << a.note << "\n";
      if (a.kind == Attempt::Kind::blocked) {
        status[i].state = RunState::waiting;
        continue;
      }
      if (a.kind == Attempt::Kind::complete) {
        if (const auto m = end_attempt(plan, folder, i, claim, a, std::nullopt)) status[i] = {RunState::ran, *m};
        continue;
      }
      commands.push_back(a.command);
      commands.back().shared_fd = claim.fd();
      command_run.push_back(i);
      claims.push_back(std::move(claim));
      attempts.push_back(std::move(a));
    }
    std::size_t started = 0, finished = 0;
    const std::size_t total = commands.size();
    run_pool(
        commands, options.jobs,
        [&](std::size_t k) {
          begin_attempt(claims[k], attempts[k]);
          out << "[" << ++started << "/" << total << "] "
              << (attempts[k].kind == Attempt::Kind::resume ? "resume " : "start ") << commands[k].label << std::endl;
        },
        [&](std::size_t k, const Outcome& o) {
          const std::size_t i = command_run[k];
          std::optional<Marker> done;
          try {
            done = end_attempt(plan, folder, i, claims[k], attempts[k], o);
          } catch (const std::exception& e) {  // one run's files, not the study: the others go on
            out << plan.runs[i].name << ": its output could not be put in place: " << e.what() << "\n";
          }
          status[i] = done ? RunStatus{RunState::ran, *done} : RunStatus{RunState::failed, attempts[k].started};
          const bool stopped = !done && (o.exit_status == 128 + SIGTERM || o.exit_status == 128 + SIGINT);
          out << "[" << ++finished << "/" << total << "] "
              << (done      ? "done "
                  : stopped ? "stopped "
                            : "FAILED ")
              << plan.runs[i].name << " in " << std::fixed << std::setprecision(1) << o.wall_seconds
              << std::defaultfloat << " s, exit status " << o.exit_status;
          if (!done) {
            out << " (log " << commands[k].log_file;
            if (stopped) out << "; it resumes from its checkpoint next time";
            out << ")";
          }
          out << std::endl;
        });
  }
}

//! The results copy of every finished run that has none yet (a folder of an older granmix).
void complete_results(const StudyPlan& plan, const StudyFolder& folder, const std::vector<RunStatus>& status) {
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    std::error_code ec;
    if (!is_finished(status[i].state) || fs::is_regular_file(folder.results(i), ec)) continue;
    fs::create_directories(folder.dir() + "/results");
    ResultsCopyOptions copy;
    copy.snapshot_times = results_snapshot_times(plan, i);
    write_results_copy(folder.output(i), folder.results(i), copy);
  }
}

//! The plot script on the finished runs; its exit status (1 when it cannot start).
int draw_figures(const StudyPlan& plan, const StudyFolder& folder, const std::vector<RunStatus>& status,
                 std::ostream& out) {
  const std::string manifest_path = folder.dir() + "/figures.toml";
  write_whole_file(manifest_path, figure_manifest(plan, folder, status));
  int plot_status = 0;
  try {
    plot_status = run_plot_script({"--manifest", manifest_path, "-o", folder.dir() + "/figures"});
  } catch (const PlotError& e) {
    out << "figures: " << e.what() << "\n";
    plot_status = 1;
  }
  if (plot_status != 0) out << "figures: the plot script failed (exit status " << plot_status << ")\n";
  return plot_status;
}

//! The unfinished runs, each with why, and their array indices (what a resubmission runs).
void report_unfinished(const StudyPlan& plan, const StudyFolder& folder, const std::vector<RunStatus>& status,
                       bool retry_failed, std::ostream& out) {
  std::string indices, kept;
  std::size_t count = 0;
  const auto bed = folder.bed_fingerprint();
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    if (is_finished(status[i].state)) continue;
    ++count;
    const bool keep =
        !retry_failed && (fails_again(plan, bed, i, status[i]) || waits_for_a_failed_run(plan, bed, i, status));
    out << "unfinished " << plan.runs[i].name << ": " << state_text(status[i].state);
    if (status[i].state == RunState::failed) {
      const int code = status[i].marker.exit_status;
      out << ", exit status " << code;
      if (code == 128 + SIGTERM) out << " (SIGTERM: under Slurm, the time limit or scancel; it resumes)";
      if (code == 128 + SIGINT) out << " (SIGINT; it resumes)";
      if (keep) out << " (the simulation failed; kept unless --retry-failed)";
      out << ", log " << folder.log(plan.runs[i].name);
    }
    if (status[i].state == RunState::waiting) out << " (for " << plan.runs[*plan.runs[i].continues].name << ")";
    out << "\n";
    std::string& list = keep ? kept : indices;
    if (status[i].state != RunState::running) list += (list.empty() ? "" : ",") + std::to_string(i);
  }
  if (count == 0) return;
  out << count << " of " << plan.runs.size() << " runs unfinished";
  if (!indices.empty())
    out << "; to run them: granmix study again, or the Slurm script again (array tasks " << indices << ")";
  if (!kept.empty()) out << "; kept failed (their simulation failed; --retry-failed runs them): " << kept;
  out << "\n";
}

int emit_slurm(const StudyPlan& plan, const StudyOptions& options, std::ostream& out) {
  // The log folder exists before anything is submitted: Slurm does not start a job whose
  // --output folder is missing (the submit step makes it too).
  fs::create_directories(plan.out_dir + "/logs/slurm");
  std::ofstream f(options.emit_slurm);
  f << slurm_script(plan, options);
  if (!f) throw IoError(options.emit_slurm, "cannot write " + options.emit_slurm);
  f.close();
  fs::permissions(options.emit_slurm, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
  const std::size_t n = plan.runs.size();
  out << "wrote " << options.emit_slurm << ": a settle job, an array of " << n << " tasks (0-" << n - 1
      << ") and a collect job; submit with: bash " << options.emit_slurm << " (or sbatch " << options.emit_slurm
      << ")\n";
  return kExitOk;
}

int print_unfinished(const StudyPlan& plan, const StudyOptions& options, const StudyFolder& folder, std::ostream& out) {
  UnfinishedReport report;
  report.settled = folder.bed_fingerprint().has_value();
  // A run another process is working on now (a task of an array still running) is its; a run
  // whose simulation failed is not resubmitted unasked, nor what continues it.
  const std::vector<RunStatus> on_disk = states_on_disk(plan, folder);
  const auto bed = folder.bed_fingerprint();
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    if (is_finished(on_disk[i].state) || on_disk[i].state == RunState::running) continue;
    if (!options.retry_failed &&
        (fails_again(plan, bed, i, on_disk[i]) || waits_for_a_failed_run(plan, bed, i, on_disk)))
      continue;
    std::string& list = plan.runs[i].continues ? report.continuations : report.runs;
    list += (list.empty() ? "" : ",") + std::to_string(i);
  }
  report.plan_hash = plan_runs_fingerprint(plan);
  print_unfinished_report(out, report);
  return kExitOk;
}

}  // namespace

int run_study(const StudyOptions& options, std::ostream& out) {
  const StudyPlan plan = plan_study(options);
  const StudyFolder folder(plan);
  const std::size_t n = plan.runs.size();
  if (!options.emit_slurm.empty()) return emit_slurm(plan, options, out);
  if (options.print_unfinished) return print_unfinished(plan, options, folder, out);
  const bool only = !options.only.empty();  // some runs: Slurm array tasks
  const std::vector<std::size_t> selected = [&] {
    if (only) return select_runs(plan, options.only);
    std::vector<std::size_t> all(n);
    for (std::size_t i = 0; i < n; ++i) all[i] = i;
    return all;
  }();

  std::size_t aliases = 0, members = 0;
  for (const auto& r : plan.runs) aliases += r.aliases.size();
  for (const auto& r : plan.runs) members += r.member > 0;
  out << "study " << plan.spec.name << ": " << n << " distinct runs (" << plan.settings.size() << " settings";
  if (plan.ensembles) out << ", " << members << " ensemble members";
  out << ", " << aliases << " duplicates run once), output in " << plan.out_dir << "\n";

  std::vector<RunStatus> status(n);
  if (options.collect_only) {
    fs::create_directories(plan.out_dir);  // where summary.csv goes, even before anything ran
    if (!folder.bed_fingerprint()) out << "bed: not settled (see " << folder.log("bed") << ")\n";
    status = states_on_disk(plan, folder);
  } else {
    for (const char* sub : {"/logs", "/runs", "/results"}) fs::create_directories(plan.out_dir + sub);
    install_stop_handlers();
    struct RemoveHandlers {
      ~RemoveHandlers() { remove_stop_handlers(); }
    } remove_handlers;

    if (const int bed_status = ensure_bed(plan, options, folder, out)) return bed_status;
    if (options.settle_only) return kExitOk;
    status = states_on_disk(plan, folder);
    std::vector<std::size_t> to_run;
    const auto bed = folder.bed_fingerprint();
    for (const std::size_t i : selected) {
      if (!options.retry_failed && fails_again(plan, bed, i, status[i])) {
        out << "keep " << plan.runs[i].name << " failed: its simulation failed (exit status " << kExitSimulationFailed
            << ", log " << folder.log(plan.runs[i].name)
            << ") and the same run fails the same way again; --retry-failed runs it\n";
        continue;
      }
      if (status[i].state == RunState::failed || status[i].state == RunState::waiting) status[i] = {};
      to_run.push_back(i);
    }
    run_runs(plan, options, folder, *folder.bed_fingerprint(), to_run, status, out);
    if (const int sig = stop_signal()) {
      if (!only) {
        write_summary_csv(plan, folder, status, folder.summary_csv());
        write_strokes_csv(plan, folder, status, folder.strokes_csv());
      }
      out << "stopped by signal " << sig << ": run the same command again to finish the study (each stopped run "
          << "resumes from its checkpoint)\n";
      return 128 + sig;
    }
    if (only) {
      bool all = true;
      for (const std::size_t i : selected) all = all && is_finished(status[i].state);
      return all ? kExitOk : kExitError;
    }
  }

  complete_results(plan, folder, status);
  write_summary_csv(plan, folder, status, folder.summary_csv());
  write_strokes_csv(plan, folder, status, folder.strokes_csv());
  out << "wrote " << folder.summary_csv() << ", " << folder.strokes_csv() << "\n";
  report_unfinished(plan, folder, status, options.retry_failed, out);
  bool all_ok = true;
  for (const auto& s : status) all_ok = all_ok && is_finished(s.state);
  if (options.no_figures) return all_ok ? kExitOk : kExitError;
  const int plot_status = draw_figures(plan, folder, status, out);
  return all_ok && plot_status == 0 ? kExitOk : kExitError;
}

}  // namespace granmix::study
