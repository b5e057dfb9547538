#pragma once
//! Which scene keys a restart may override (restart.hpp has the restart itself), free of
//! Kokkos for the host-only study code.

#include <string>

namespace granmix {

//! Whether a restart may override the scene key key: time.duration, output.checkpoint_interval,
//! guard.* (the rest of the scene is the checkpoint's).
bool restart_may_change(const std::string& key);

}  // namespace granmix
