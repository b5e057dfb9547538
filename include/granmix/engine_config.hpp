#pragma once
//! The engine's inputs: time step, gravity, contact materials and law, walls, bar, binning
//! region, Verlet skin and the stability guard's limits (EngineConfig), with the law, time
//! integrator and Gear variant choices it names.
#include <granmix/contact_law.hpp>
#include <granmix/normal_law.hpp>
#include <granmix/storage_order.hpp>
#include <granmix/types.hpp>
#include <granmix/walls.hpp>

#include <optional>

namespace granmix {

//! Which c0 the translational Gear corrector uses (see gear.hpp).
enum class GearVariant { velocity_forces, position_forces };
//! The time integrator: Gear's six-value predictor-corrector (the paper's), or velocity
//! Verlet (kernels/verlet_step.hpp), which keeps five of its twelve state fields.
enum class TimeScheme { gear6, verlet };

struct EngineConfig {
  real dt = 1e-5;
  Vec3 gravity{0, -10, 0};
  ContactParams particle;
  ContactParams wall;
  NormalLaw law = NormalLaw::hooke;
  TimeScheme scheme = TimeScheme::gear6;
  GearVariant gear = GearVariant::velocity_forces;  //!< the Gear variant (scheme gear6 only)
  PlaneWalls planes;
  bool has_bar = false;
  BarMotion bar;
  //! The drive's force limit [N] (bar_drive.hpp); none: the rigid drive, the bar where the
  //! schedule puts it whatever the particles push back.
  std::optional<real> bar_max_force;
  Vec3 grid_lo{0, 0, 0}, grid_hi{1, 1, 1};  //!< binning region; particles outside share border cells
  real skin = 1e-3;                         //!< Verlet skin [m]; the list is rebuilt at skin/2 displacement
  bool rebuild_every_step = false;          //!< for tests: ignore the skin criterion
  //! The order the particles are stored in (storage_order.hpp), renewed at a list build when
  //! more than resort_disorder of the particles stand out of it (storage_disorder.hpp): 0 sorts
  //! at every build that finds any particle out of order, 1 never after the first.
  StorageOrder storage_order = StorageOrder::cells;
  real resort_disorder = 0;
  //! CPU backends with more than one thread: each thread computes its particles' contacts and
  //! finishes them in storage order in one launch (kernels/in_order_step.hpp), bitwise the two
  //! whole-bed launches' results (false: those launches, as on a GPU and on one thread, where
  //! the in-order step gains nothing).
  bool in_order_step = true;
  //! The in-order step's particle groups; 0: one per thread, and none on one thread (tests and
  //! benchmarks set a count, which runs it on any thread count).
  int in_order_groups = 0;
  //! Stability guard (guard.hpp, which turns these into the kernels' GuardLimits; a limit that
  //! is not positive is off), checked on the device at every step: an overlap above this
  //! fraction of the reduced radius, or a particle farther than guard_margin outside the
  //! binning region, or a NaN/Inf, raises an EngineError at the end of the advance() call.
  //! 2: up to it the contact point stays inside both spheres; the paper's scene with a rigid
  //! drive wedges particles between the bar and an end wall at 1.3-1.4 of the reduced radius
  //! (measured, apps/scenes/README.md); an unstable step overshoots any such bound within a few steps.
  //! Wall and bar contacts trip at min(guard_overlap, 1) of the radius: the centre at the face.
  real guard_overlap = 2.0;
  real guard_margin = 0.05;  //!< [m]; always on
  //! A particle faster than this [m/s] after a corrector pass trips the guard (kErrorSpeed):
  //! the cheap per-step sign of an energy blow-up. 0 = off (the default here; a scene's
  //! [guard] max_speed sets it, see make_engine_config).
  real guard_speed = 0;
};

}  // namespace granmix
