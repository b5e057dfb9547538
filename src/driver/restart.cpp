// Continuing a run from its checkpoint (see restart.hpp).
#include "driver/restart.hpp"

#include <io/io_error.hpp>
#include <scene/engine_config.hpp>
#include <scene/input_error.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>

namespace granmix {

namespace {

//! Whether the override text key=value sets a key a restart may change.
bool restart_override_allowed(const std::string& o) {
  const auto eq = o.find('=');
  std::string key = o.substr(0, eq);
  key.erase(0, key.find_first_not_of(" \t"));
  key.erase(key.find_last_not_of(" \t") + 1);
  return restart_may_change(key);
}

}  // namespace

bool restart_may_change(const std::string& key) {
  // The guard's limits only decide when a run stops, not its trajectory: after a trip, the
  // last good state continues with a changed limit.
  return key == "time.duration" || key == "output.checkpoint_interval" || key.rfind("guard.", 0) == 0;
}

Scene continued_scene(const Scene& stored, const std::vector<std::string>& overrides, const std::string& origin) {
  Scene s = parse_scene(to_toml(stored), overrides, origin);
  // The window that defaulted to [0, duration] follows a new duration.
  if (s.time.duration != stored.time.duration && stored.analysis.window[0] == 0 &&
      stored.analysis.window[1] == stored.time.duration) {
    // pi_mean_window defaults to the window, and follows it as the window does.
    const bool pi_window_followed = stored.analysis.pi_mean_window == stored.analysis.window;
    s.analysis.window = {0.0, s.time.duration};
    if (pi_window_followed) s.analysis.pi_mean_window = s.analysis.window;
  }
  return s;
}

std::string restart_output_path(const std::string& checkpoint, const std::string& recorded_output) {
  return (std::filesystem::path(checkpoint).parent_path() / std::filesystem::path(recorded_output).filename()).string();
}

Scene resolve_restart_scene(const RunOptions& o) {
  if (!o.scene_file.empty())
    throw InputError("--restart", "--restart takes the scene from the checkpoint; do not give a scene file too");
  if (!o.initial_file.empty()) throw InputError("--restart", "--restart and --initial exclude each other");
  if (!o.initial_checkpoint.empty())
    throw InputError("--restart",
                     "--restart and --initial-checkpoint exclude each other (--restart continues the "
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
  Scene s = continued_scene(parse_scene(header.scene, {}, origin), o.overrides, origin);
  s.output.file = o.output_file.empty() ? restart_output_path(o.restart_file, header.output) : o.output_file;
  if (same_file(s.output.file, o.restart_file))
    throw InputError("-o", "the output " + s.output.file + " is the --restart checkpoint; it would be overwritten");
  if (!(header.dt > 0) || !std::isfinite(header.dt) || header.step < 0)
    throw InputError("--restart", "--restart: " + o.restart_file + ": bad checkpoint clock (step, dt)");
  const double t_end = s.time.duration, t_ckpt = static_cast<double>(header.step) * header.dt;
  if (!(make_schedule(s, header.dt, false, false).total_steps > header.step))
    throw InputError("time.duration", "--restart: the checkpoint is at t = " + message_number(t_ckpt) +
                                          " s, time.duration = " + message_number(t_end) +
                                          " s is not later; continue with --set time.duration=T for a T > " +
                                          message_number(t_ckpt));
  return s;
}

Restart read_restart(const Scene& scene, const RunOptions& options) {
  Restart r;
  try {
    r.checkpoint = read_checkpoint(options.restart_file);
  } catch (const IoError& e) {
    throw InputError("--restart", std::string("--restart: ") + e.what());
  }
  auto bad = [&options](const std::string& why) {
    return InputError("--restart", "--restart " + options.restart_file + ": " + why);
  };
  const Checkpoint& c = r.checkpoint;
  r.config = make_engine_config(scene, c.extent);
  if (std::memcmp(&r.config.dt, &c.dt, sizeof c.dt) != 0)
    throw bad("its scene and bed extent give dt = " + message_number(r.config.dt) +
              " s, it was written with dt = " + message_number(c.dt) + " s");
  r.schedule = make_schedule(scene, r.config.dt, false, false);
  if (r.schedule.steps_per_row != c.steps_per_row || r.schedule.steps_per_snapshot != c.steps_per_snapshot)
    throw bad("its schedule (steps per row, per snapshot) differs from its scene's");
  if (r.schedule.total_steps <= c.step) throw bad("time.duration is not later than the checkpoint");
  RestartPoint& p = r.point;
  p.checkpoint = options.restart_file;
  p.step = c.step;
  p.next_row = c.next_row;
  p.next_snapshot = c.next_snapshot;
  p.last_snapshot_step = c.last_snapshot_step;
  p.row_columns = c.row_columns;
  p.last_row = c.last_row;
  p.append = options.output_file.empty() ||
             same_file(options.output_file, restart_output_path(options.restart_file, c.output));
  return r;
}

}  // namespace granmix
