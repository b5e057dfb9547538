#pragma once
//! What `granmix run` starts from when it does not make its own bed, and when it re-settles.
//!
//!  - `--initial FILE`, a granmix output file: its last snapshot (x, v, w, r, id; mass and
//!    inertia from the run's material.density). No contact history: every tangential spring
//!    starts at zero and the Gear derivatives are those of the forces of that state
//!    (StartMode::fresh).
//!  - `--initial-checkpoint CKPT`, a checkpoint (`<stem>.checkpoint.h5`, for instance the one a
//!    --settle-only run writes at t = 0 beside its output): the full particle state (every Gear
//!    derivative, the wall and bar history) and the particle-particle history, taken as they are
//!    (StartMode::resume), mass and inertia from the run's material.density, and the engine
//!    built from the checkpoint's bed extent. A new run starts at t = 0 from that state (unlike
//!    --restart, which continues the checkpoint's own run and scene). With a scene whose forces
//!    at rest are the checkpoint's (resettle_keys empty) the run is the checkpoint's bed
//!    continued bit for bit, as if it had settled in this run; this is how `granmix study`
//!    starts its runs from the settled bed.
//!
//! Re-settling: a bed settled under one material is not at rest under another (a softer or
//! denser bed sinks, a stiffer or lighter one springs up, a lower friction lets stored
//! tangential springs slip). A run from a checkpoint whose scene changes any key that enters the
//! forces on a bed at rest (resettle_keys) therefore settles again, bar at rest, by the same
//! rest rule as the first settling (RunJob, SettleRule: kinetic energy below 1e-6 M |g| r_max
//! at two checks 0.01 s apart), for at most time.resettle seconds, before its t = 0. The
//! damping keys are not among them: they act only on moving contacts.
//!
//! Why 0.5 s by default: the paper study's bed (paper.toml, 2 s of settling) itself ends its
//! settling by the time limit, at 3.74e-6 J (its rest threshold is 8.98e-7 J). Re-settled from
//! its checkpoint for 0.5 s, the study's largest changes end at 1.75e-6 J (E = 0.6e7 Pa) and
//! 1.31e-6 J (density 500 kg/m^3; threshold 6.42e-7 J): quieter than the bed they start from,
//! though not at rest by the rule either, which 0.5 s of the study's 100 s runs cannot buy.
#include <granmix/pair_history.hpp>
#include <granmix/particles.hpp>

#include <scene/bed.hpp>
#include <scene/scene.hpp>

#include <optional>
#include <string>
#include <vector>

namespace granmix {

struct InitialState {
  HostParticles particles;  //!< mass and inertia from the run's density
  //! From a checkpoint only: its pair history, its scene and the bed extent it was built from.
  std::optional<PairHistory> history;
  std::optional<Scene> scene;
  std::optional<BedExtent> extent;

  bool from_checkpoint() const { return history.has_value(); }
};

//! --initial-checkpoint: the checkpoint's state as described above. Throws InputError (key
//! "--initial-checkpoint") when the file is missing, not a checkpoint, damaged, or holds a
//! centre beyond one of the scene's walls or inside the bar at rest.
InitialState read_initial_checkpoint(const std::string& path, const Scene& scene);

//! --initial: the last snapshot of a granmix output file as a host store. Throws InputError
//! (key "--initial") when the file is missing, not HDF5, truncated, has no snapshot (a
//! checkpoint: the message points to --initial-checkpoint), or holds non-finite values,
//! r <= 0, repeated ids, or a centre beyond one of the scene's walls or inside the bar at rest.
HostParticles read_initial_bed(const std::string& path, const Scene& scene);

//! The keys whose values differ between the checkpoint's scene `bed` and the run's scene `run`
//! among those that change the forces on a bed at rest: material.density, physics.gravity,
//! contact.normal, and youngs_modulus, poisson_ratio, shear_modulus, friction of material and of
//! wall_material. Empty: no re-settling.
std::vector<std::string> resettle_keys(const Scene& bed, const Scene& run);

}  // namespace granmix
