#pragma once
//! Restart checkpoints of `granmix run`: the full state of a run between two time-series rows,
//! enough to continue it bit for bit (`granmix run --restart FILE`).
//!
//! What a checkpoint holds (one HDF5 file, `<output stem>.checkpoint.h5` beside the output):
//!   /                      attributes
//!     granmix_checkpoint   checkpoint layout version (its presence marks a checkpoint)
//!     granmix_version, backend, threads   of the run that wrote it (for information)
//!     scene                the resolved scene as TOML (to_toml)
//!     output               the output file's name (the file beside the checkpoint it continues)
//!     step, dt, t          the engine's clock: t = step * dt (t only for readers; step is exact)
//!     bar_moving           the stirrer's motion flag (0/1); with step it fixes the bar's phase
//!     bar_offset, bar_velocity, bar_shift, bar_force_x, bar_stalled_steps
//!                          the force-limited drive's state (BarDrive; zeros with the rigid drive)
//!     next_row             /timeseries rows written up to and including this state's row
//!     next_snapshot        snapshots written (the index the next one gets)
//!     last_snapshot_step   step of the last snapshot written (-1: none)
//!     steps_per_row, steps_per_snapshot   the schedule it ran on (checked on restart)
//!     extent_rmin, extent_rmax, extent_height, extent_vmax
//!                          the bed extent the engine configuration was made from (binning
//!                          grid, dt = "auto"), so that a restart rebuilds the same EngineConfig
//!     settle_steps, settle_time, settle_energy, settle_threshold, settle_at_rest
//!                          how the run settled (reported again in the restarted run's summary)
//!     particles            N
//!     last_row_columns     the output's /timeseries column names, joined by ','
//!   The attributes that hold a member of Checkpoint are listed once, in this order, by
//!   Checkpoint::for_each_attribute, which the writer and the reader both walk; granmix_checkpoint,
//!   t, particles and last_row_columns are derived from the state and written apart.
//!   /last_row              (float64, one per column) the /timeseries row written at this
//!                          state: how a restart recognises its own output
//!   /particles/<field>     every field of the ParticleStore, named as in for_each_field, in
//!                          storage order, shape = the View's extents (N, N x 3, N x 7 x 3),
//!                          float64 or int64; written and read generically over for_each_field,
//!                          so a field added to the store is checkpointed without a change here
//!   /pair_history/owner, partner (M int64), delta (M x 3 float64)
//!                          the particle-particle tangential history (Simulation::export_history)
//!   /t0_positions/id (N int64, increasing), x (N x 3 float64)   optional
//!                          the particles' positions at the run's t = 0 (the settled bed): the
//!                          reference of the Doucet_position index (analysis/doucet.hpp), which
//!                          a restart carries on. A checkpoint without it (one of an older
//!                          granmix, or of a run with analysis.doucet = false) is still read: the
//!                          restart then takes the reference from its output's snapshot 000000
//!                          (driver/position_reference.hpp). Adding it kept the layout version:
//!                          a reader that does not know the group ignores it.
//!
//! No random number generator is used during a run: the only randomness is the bed insertion,
//! which happens before settling, so there is no RNG state to save. Wall and bar history are
//! the store's wall_history field.
//!
//! Writing is atomic: the file is written to `<checkpoint>.tmp-<pid>` in the same folder, made
//! durable (fsync), then renamed over the old checkpoint, so a process killed at any moment
//! leaves either the old or the new checkpoint, never a partial one (a killed write may leave
//! its .tmp-<pid> file behind; it is never read).
#include <granmix/bar_drive.hpp>
#include <granmix/pair_history.hpp>
#include <granmix/particles.hpp>

#include <io/layout.hpp>
#include <scene/bed_extent.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace granmix {

constexpr long long kCheckpointLayoutVersion = 2;  //!< 2: the bar drive's state

struct Checkpoint {
  std::string scene;   //!< the resolved scene (to_toml)
  std::string output;  //!< the output file the run wrote (as the run named it)
  std::string version, backend;
  int threads = 1;
  std::int64_t step = 0;
  double dt = 0;
  bool bar_moving = false;
  BarDrive bar_drive;
  std::int64_t next_row = 0, next_snapshot = 0, last_snapshot_step = -1;
  std::int64_t steps_per_row = 0, steps_per_snapshot = 0;
  BedExtent extent;
  std::int64_t settle_steps = 0;
  double settle_time = 0, settle_energy = 0, settle_threshold = 0;
  bool settle_at_rest = false;
  HostParticles particles;
  PairHistory history;
  std::vector<std::string> row_columns;  //!< the output's /timeseries columns
  std::vector<double> last_row;          //!< their values in the row at this state
  //! The positions at the run's t = 0 by id (/t0_positions): t0_id increasing, t0_x 3 per id;
  //! both empty where the checkpoint has none.
  std::vector<std::int64_t> t0_id;
  std::vector<double> t0_x;

  double time() const { return static_cast<double>(step) * dt; }

  //! f(name, member) for every root attribute that holds a member, in file order; a member is
  //! a std::string, a bool (stored 0/1), an int, a std::int64_t or a double.
  template <class F>
  void for_each_attribute(F&& f) {
    attributes_of(*this, f);
  }
  template <class F>
  void for_each_attribute(F&& f) const {
    attributes_of(*this, f);
  }

 private:
  template <class Self, class F>
  static void attributes_of(Self& c, F& f) {
    f(layout::kVersionAttribute, c.version);
    f("backend", c.backend);
    f("threads", c.threads);
    f("scene", c.scene);
    f("output", c.output);
    f("step", c.step);
    f("dt", c.dt);
    f("bar_moving", c.bar_moving);
    f("bar_offset", c.bar_drive.offset);
    f("bar_velocity", c.bar_drive.velocity);
    f("bar_shift", c.bar_drive.shift);
    f("bar_force_x", c.bar_drive.force_x);
    f("bar_stalled_steps", c.bar_drive.stalled_steps);
    f("next_row", c.next_row);
    f("next_snapshot", c.next_snapshot);
    f("last_snapshot_step", c.last_snapshot_step);
    f("steps_per_row", c.steps_per_row);
    f("steps_per_snapshot", c.steps_per_snapshot);
    f("extent_rmin", c.extent.rmin);
    f("extent_rmax", c.extent.rmax);
    f("extent_height", c.extent.height);
    f("extent_vmax", c.extent.vmax);
    f("settle_steps", c.settle_steps);
    f("settle_time", c.settle_time);
    f("settle_energy", c.settle_energy);
    f("settle_threshold", c.settle_threshold);
    f("settle_at_rest", c.settle_at_rest);
  }
};

//! `<output stem>.checkpoint.h5` in the output's folder ("run/out.h5" -> "run/out.checkpoint.h5",
//! "out" -> "out.checkpoint.h5").
std::string checkpoint_path(const std::string& output);

//! Writes c to path atomically (see above). Throws IoError; the old checkpoint is then intact.
void write_checkpoint(const std::string& path, const Checkpoint& c);

//! Reads and checks a checkpoint (layout, shapes, types, finite state, consistent counts).
//! Needs an initialized Kokkos (the particles are host Views). Throws IoError naming the file.
Checkpoint read_checkpoint(const std::string& path);

//! True when path opens as HDF5 and carries the granmix_checkpoint attribute (a granmix output
//! file does not); false for anything else, a missing or unreadable file included.
bool is_checkpoint_file(const std::string& path);

//! Only the scene text and the output name of a checkpoint (no Kokkos needed). Throws IoError.
struct CheckpointHeader {
  std::string scene, output;
  std::int64_t step = 0;
  double dt = 0;
};
CheckpointHeader read_checkpoint_header(const std::string& path);

}  // namespace granmix
