// The scene of `granmix run` (see run_options.hpp).
#include "driver/run_options.hpp"

#include "driver/restart.hpp"
#include "driver/schedule.hpp"

#include <scene/input_error.hpp>

#include <filesystem>

namespace granmix {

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
      throw InputError("time.duration",
                       "scene error: time.duration = 0 only settles the bed, but " +
                           std::string(!initial ? "time.settle = 0" : "--initial skips settling") +
                           ": nothing to run (allowed: time.duration > 0, or time.settle > 0 without --initial)");
  }
  if (!o.output_file.empty()) s.output.file = o.output_file;
  // Counts of steps for a given dt are checked in make_schedule; this catches absurd
  // durations early for a dt the scene fixes.
  if (!s.time.dt_auto) make_schedule(s, s.time.dt, s.time.settle > 0, false);
  return s;
}

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  return std::filesystem::equivalent(a, b, ec) && !ec;
}

}  // namespace granmix
