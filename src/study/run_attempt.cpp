// One resumable attempt at one run (see run_attempt.hpp).
#include "study/run_attempt.hpp"

#include <driver/run_analysis.hpp>
#include <driver/schedule.hpp>
#include <io/checkpoint.hpp>
#include <io/io_error.hpp>
#include <io/results_copy.hpp>
#include <io/summary.hpp>
#include <scene/input_error.hpp>
#include <scene/scene.hpp>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

namespace granmix::study {

namespace fs = std::filesystem;

namespace {

std::string started_marker(const std::string& work_dir) { return work_dir + "/started"; }

std::string seconds_text(double t) {
  std::ostringstream s;
  s << std::setprecision(6) << t;
  return s.str();
}

bool has_p_b(const std::string& file) {
  std::error_code ec;
  return fs::is_regular_file(file, ec) && read_summary(file, {"P_B"}).has_value();
}

//! The command of a child `granmix run` writing into the work folder.
Command child(const StudyPlan& plan, const StudyFolder& folder, const PlannedRun& r, std::vector<std::string> args,
              int threads, bool append_log) {
  Command c{r.name, {plan.granmix, "run"}, folder.log(r.name), append_log};
  c.argv.insert(c.argv.end(), args.begin(), args.end());
  c.argv.insert(c.argv.end(), {"--threads", std::to_string(threads)});
  return c;
}

}  // namespace

std::vector<double> results_snapshot_times(const StudyPlan& plan, std::size_t run) {
  std::vector<double> times;
  const PlannedRun& r = plan.runs[run];
  for (const FigureSpec& f : plan.spec.figures) {
    if (f.kind != "particles") continue;
    for (const std::string& name : f.runs) {
      bool shows = name == r.name || name == r.setting;
      for (const auto& a : r.aliases) shows = shows || a == name;
      for (const Setting& s : plan.settings)
        if (s.name == r.setting)
          for (const auto& a : s.aliases) shows = shows || a == name;
      if (shows) times.insert(times.end(), f.times.begin(), f.times.end());
    }
  }
  return times;
}

Attempt prepare_attempt(const StudyPlan& plan, const StudyFolder& folder, std::size_t run, const RunClaim& claim,
                        const std::string& bed_fingerprint, int threads) {
  const PlannedRun& r = plan.runs[run];
  Attempt a;
  a.work_dir = folder.work_dir(r.name, claim);
  const std::string fingerprint = run_fingerprint(plan, r, bed_fingerprint);
  // Where the run starts from: the bed, or its base's finished run.
  std::string bed = bed_fingerprint, start = "bed";
  if (r.continues) {
    const auto base = folder.finished(*r.continues);
    bed.clear();
    start = "continues " + (base ? base->fingerprint : std::string("?"));
  }
  const bool resumable = claim.state() == RunClaim::State::held;
  const auto started = resumable ? read_marker(started_marker(a.work_dir)) : std::nullopt;

  // Its own checkpoint, when it started from the same place and the checkpoint's scene is, read
  // by today's granmix, the planned one (a continuation's first: its base's end).
  if (started && started->bed == bed && started->start == start && !started->stem.empty()) {
    a.started = *started;
    a.stem = started->stem;
    const std::string output = a.work_dir + "/" + a.stem + ".h5";
    const std::string checkpoint = checkpoint_path(output);
    std::error_code ec;
    if (!fs::exists(output, ec) && has_p_b(folder.output(run)) && folder.holds_run(run, folder.output(run))) {
      // Stopped while its finished files moved into runs/: only the bookkeeping is left.
      a.kind = Attempt::Kind::complete;
      a.note = "complete " + r.name + " (it had finished; its files had moved into runs/)";
      return a;
    }
    try {
      const CheckpointHeader h = read_checkpoint_header(checkpoint);
      const Scene scene = parse_scene(h.scene, {}, checkpoint + ":/scene");
      const double t = static_cast<double>(h.step) * h.dt;
      const bool at_end = make_schedule(scene, h.dt, false, false).total_steps <= h.step;
      const std::string recorded = canonical_scene_text(h.scene, checkpoint);
      const bool own = recorded == r.scene_toml;
      if (!own && !(r.continues && recorded == plan.runs[*r.continues].scene_toml))
        throw InputError("", "another scene");
      if (own && at_end) {
        // Stopped after its end checkpoint: its /summary may be missing or half written.
        a.kind = Attempt::Kind::complete;
        a.note = "complete " + r.name + " (it had reached its end at t = " + seconds_text(t) + " s)";
        write_timeseries_summary(output, scene);
        return a;
      }
      a.kind = Attempt::Kind::resume;
      std::vector<std::string> args{"--restart", checkpoint};
      for (const auto& o : r.continue_overrides) args.insert(args.end(), {"--set", o});
      a.command = child(plan, folder, r, args, threads, true);
      a.started.resumed += (a.started.resumed.empty() ? "" : ",") + seconds_text(t);
      a.note = "resume " + r.name + " from t = " + seconds_text(t) + " s (its checkpoint " + checkpoint + ")";
      return a;
    } catch (const IoError&) {
      a.note = r.name + ": no readable checkpoint in " + a.work_dir + ": starting again";
    } catch (const InputError&) {
      a.note = r.name + ": its checkpoint is of another scene (the study changed the run): starting again";
    }
  } else if (started) {
    a.note = r.name + ": its bed or its base changed since its checkpoint: starting again";
  }

  a.kind = Attempt::Kind::fresh;
  a.started = Marker{};
  a.started.fingerprint = fingerprint;
  a.started.bed = bed;
  a.started.start = start;
  a.started.wall_seconds = 0;
  if (r.continues) {
    const std::size_t base = *r.continues;
    const std::string base_output = folder.output(base), base_checkpoint = folder.end_checkpoint(base);
    std::error_code ec;
    if (!folder.finished(base) || !fs::is_regular_file(base_output, ec) || !fs::is_regular_file(base_checkpoint, ec)) {
      a.kind = Attempt::Kind::blocked;
      a.note = r.name + " waits for " + plan.runs[base].name + "'s output and end checkpoint in " + folder.dir() +
               "/runs (run it here first)";
      return a;
    }
    folder.clear_work(r.name, claim);
    // The base's checkpoint continues the output it recorded, by that name, beside it.
    try {
      a.stem = fs::path(read_checkpoint_header(base_checkpoint).output).stem().string();
    } catch (const IoError&) {
      a.stem = plan.runs[base].name;
    }
    fs::copy_file(base_output, a.work_dir + "/" + a.stem + ".h5");
    fs::copy_file(base_checkpoint, a.work_dir + "/" + a.stem + ".checkpoint.h5");
    std::vector<std::string> args{"--restart", a.work_dir + "/" + a.stem + ".checkpoint.h5"};
    for (const auto& o : r.continue_overrides) args.insert(args.end(), {"--set", o});
    a.command = child(plan, folder, r, args, threads, false);
  } else {
    folder.clear_work(r.name, claim);
    a.stem = r.name;
    std::vector<std::string> args = r.run_args;
    args.insert(args.end(), {"--initial-checkpoint", folder.bed_checkpoint(), "-o", a.work_dir + "/" + a.stem + ".h5"});
    a.command = child(plan, folder, r, args, threads, false);
  }
  a.started.stem = a.stem;
  return a;
}

void begin_attempt(const RunClaim& claim, const Attempt& a) {
  // Written when the child starts, not when it is planned: a run that never started has
  // nothing to resume and nothing to say.
  if (claim.state() == RunClaim::State::held) write_marker(started_marker(a.work_dir), a.started);
}

std::optional<Marker> end_attempt(const StudyPlan& plan, const StudyFolder& folder, std::size_t run,
                                  const RunClaim& claim, Attempt& a, const std::optional<Outcome>& outcome) {
  const PlannedRun& r = plan.runs[run];
  Marker& m = a.started;
  if (outcome) m.wall_seconds = (std::isnan(m.wall_seconds) ? 0 : m.wall_seconds) + outcome->wall_seconds;
  m.exit_status = outcome ? outcome->exit_status : 0;
  std::error_code ec;
  const std::string work_output = a.work_dir + "/" + a.stem + ".h5";
  const bool in_work = fs::exists(work_output, ec);
  const std::string output = in_work ? work_output : folder.output(run);
  // The same check as a later skip: exit 0 is not enough, the file must have P_B.
  const bool ok = m.exit_status == 0 && has_p_b(output);
  if (!ok) {
    if (m.exit_status == 0) m.exit_status = 1;  // exited 0 but no usable output
    if (claim.state() == RunClaim::State::held) write_marker(started_marker(a.work_dir), m);
    // Stopped runs too: under Slurm a SIGTERM is the time limit or scancel, worth naming.
    write_marker(folder.failed_marker(run), m);
    return std::nullopt;
  }
  // In an order that a stop at any point leaves to be completed: the results copy (from the
  // output where it is), the files into runs/, then the marker that makes the run finished.
  fs::create_directories(folder.dir() + "/runs");
  fs::create_directories(folder.dir() + "/results");
  ResultsCopyOptions copy;
  copy.snapshot_times = results_snapshot_times(plan, run);
  write_results_copy(output, folder.results(run), copy);
  // The output first: a next attempt that finds it in runs/ finishes what is left here.
  if (in_work) fs::rename(work_output, folder.output(run));
  const std::string checkpoint = checkpoint_path(work_output);
  if (fs::is_regular_file(checkpoint, ec)) fs::rename(checkpoint, folder.end_checkpoint(run));
  // The ParaView sidecar names the output it describes: kept where that name is the run's.
  const std::string xdmf = a.work_dir + "/" + a.stem + ".xdmf";
  if (a.stem == r.name && fs::is_regular_file(xdmf, ec)) fs::rename(xdmf, folder.dir() + "/runs/" + r.name + ".xdmf");
  Marker done;
  done.fingerprint = m.fingerprint;
  // What the run started from, as its attempts recorded it.
  done.bed = m.bed;
  done.start = m.start;
  done.wall_seconds = m.wall_seconds;
  done.exit_status = 0;
  done.resumed = m.resumed;
  fs::remove(folder.failed_marker(run), ec);
  write_marker(folder.done_marker(run), done);
  folder.remove_work(r.name, claim);
  return done;
}

}  // namespace granmix::study
