#pragma once
//! The force-limited bar drive (scene key stirrer.max_force): the bar follows its schedule
//! (BarMotion) at no more than the scheduled speed, and stands still in a step where the
//! particles push back along its direction of motion with more than the limit, as a drive
//! with a slip clutch would. When the schedule turns, the bar follows it again from where it
//! stands; it never goes past the scheduled extremes (it waits there for the turn).
//!
//! The bar's position is the schedule's plus a shift that changes only when the bar stalls or
//! waits at an extreme, so a bar that never stalls is where the rigid drive puts it, bit for
//! bit. The state is a few host numbers, advanced once per step before the forces of that step
//! (Simulation), and saved in the checkpoint so that a resumed run goes on bit for bit.
#include <granmix/walls.hpp>

#include <cstdint>

namespace granmix {

struct BarDrive {
  real offset = 0;    //!< left face from BarMotion::origin.x along x [m]
  real velocity = 0;  //!< x-velocity the contacts see [m/s]: the scheduled speed, or 0 while it stands
  real shift = 0;     //!< offset minus the schedule's offset (0 while the bar has never stalled)
  //! The x-force the particles exerted on the bar at the last force evaluation [N] (what the
  //! next step's decision reads).
  real force_x = 0;
  std::int64_t stalled_steps = 0;  //!< steps stood still because of the limit, since t = 0 of the engine

  //! Whether the particles push back along a motion at `speed` with more than max_force.
  static bool holds_back(real force_x, real speed, real max_force) {
    return speed > 0 ? -force_x > max_force : (speed < 0 ? force_x > max_force : false);
  }

  //! Moves the bar to time t (the next step's), given force_x from the last evaluation.
  void step(const BarMotion& motion, real t, bool moving, real max_force) {
    const BarMotion::Scheduled s = motion.schedule(t, moving);
    if (s.speed == 0) {  // the schedule stands (the bar at rest while the bed settles)
      velocity = 0;
      return;
    }
    if (holds_back(force_x, s.speed, max_force)) {
      velocity = 0;
      shift = offset - s.offset;
      ++stalled_steps;
      return;
    }
    real next = s.offset + shift;
    velocity = s.speed;
    if (shift != 0 && (next < 0 || next > motion.stroke)) {
      // Early at an extreme (it stood still on the way back): it waits there for the turn.
      next = next < 0 ? 0 : motion.stroke;
      shift = next - s.offset;
      velocity = 0;
    }
    offset = next;
  }

  BarState bar(const BarMotion& motion) const { return motion.placed(offset, velocity); }

  bool operator==(const BarDrive& o) const {
    return offset == o.offset && velocity == o.velocity && shift == o.shift && force_x == o.force_x &&
           stalled_steps == o.stalled_steps;
  }
};

}  // namespace granmix
