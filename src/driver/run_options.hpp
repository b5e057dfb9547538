#pragma once
//! The options of `granmix run` and the scene they resolve to (step 1 of run_job.hpp).
#include <scene/scene.hpp>

#include <string>
#include <vector>

namespace granmix {

struct RunOptions {
  std::string scene_file;              //!< empty: the built-in paper scene
  std::vector<std::string> overrides;  //!< --set table.key=value, in order
  std::string initial_file;            //!< --initial: start from this file's last snapshot
  std::string
      initial_checkpoint;    //!< --initial-checkpoint: start from this checkpoint's state (scene/initial_state.hpp)
  std::string output_file;   //!< -o: replaces output.file when non-empty
  std::string backend;       //!< "serial", "openmp"; empty: default_backend()
  int threads = 0;           //!< --threads; 0: Kokkos's default
  bool settle_only = false;  //!< settle, write t = 0, stop (time.duration unused)
  bool quiet = false;        //!< no progress lines
  std::string restart_file;  //!< --restart: continue the run of this checkpoint
};

//! The scene (a file or the built-in paper scene), --set overrides and -o applied, fully
//! validated before any work. Throws InputError (bad scene, bad override, unreadable file,
//! empty -o; with restart_file: see resolve_restart_scene in restart.hpp).
Scene resolve_scene(const RunOptions& options);

//! True when both paths name one existing file.
bool same_file(const std::string& a, const std::string& b);

}  // namespace granmix
