#pragma once
//! `granmix run --restart CKPT`: continuing a run from its checkpoint.
//!
//! The scene is the one in the checkpoint; only time.duration (the total simulated time to
//! reach, counted from t = 0 after settling), output.checkpoint_interval and the guard.* limits
//! may be overridden. When time.duration is overridden and analysis.window was the default
//! [0, old duration], the window follows it to [0, new duration]. The engine resumes bit for
//! bit (StartMode::resume, the pair history, the clock, the bar's flag and drive, the same
//! EngineConfig from the recorded bed extent). Without -o the output beside the checkpoint (its
//! recorded name, in the checkpoint's folder) is continued: rows and snapshots written after the
//! checkpoint by an interrupted run are cut off first (io/output_truncation.hpp) and written
//! again, so none is duplicated. With -o naming another file, a new file starts at the
//! checkpoint: its first row and snapshot 000000 are the checkpoint's state at t = step * dt.
#include "driver/restart_keys.hpp"
#include "driver/run_options.hpp"
#include "driver/schedule.hpp"

#include <granmix/engine_config.hpp>
#include <io/checkpoint.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace granmix {

//! The scene of a restart (RunOptions::restart_file set). Throws InputError for an unreadable
//! checkpoint, an override other than those above, a scene file or --initial or
//! --settle-only given too, an output that is the checkpoint, or a time.duration that is not
//! later than the checkpoint.
Scene resolve_restart_scene(const RunOptions& options);

//! The scene a restart of a run of scene `stored` runs with these overrides (of the keys above):
//! the overrides applied, and an analysis window that was [0, duration] following a new
//! duration (pi_mean_window with it, when it was the window). What a study plans for a
//! continuation. Throws InputError as parse_scene; origin names the source in messages.
Scene continued_scene(const Scene& stored, const std::vector<std::string>& overrides, const std::string& origin);

//! The output a restart continues when -o is not given: the checkpoint's recorded output name
//! in the checkpoint's folder.
std::string restart_output_path(const std::string& checkpoint, const std::string& recorded_output);

//! What a restart takes from its checkpoint besides the engine state.
struct RestartPoint {
  std::string checkpoint;
  std::int64_t step = 0, next_row = 0, next_snapshot = 0, last_snapshot_step = -1;
  bool append = true;  //!< continue the checkpoint's own output (false: a new file, -o)
  std::vector<std::string> row_columns;
  std::vector<double> last_row;  //!< the row at the checkpoint, to recognise its output
};

//! A restart's checkpoint, read and checked against the scene resolved from it.
struct Restart {
  Checkpoint checkpoint;
  EngineConfig config;  //!< from the scene and the recorded bed extent: the checkpoint's dt
  Schedule schedule;
  RestartPoint point;
};

//! Reads options.restart_file and checks that scene gives its dt and schedule and runs past
//! it. Throws InputError (key "--restart") otherwise.
Restart read_restart(const Scene& scene, const RunOptions& options);

}  // namespace granmix
