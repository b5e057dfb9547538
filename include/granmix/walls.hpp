#pragma once
//! Rigid boundaries: the box's plane walls and the stirrer bar (a moving axis-aligned box).
#include <granmix/types.hpp>

#include <cmath>

namespace granmix {

//! Up to six axis-aligned planes of a box. Plane k bounds axis k/2 from below (even k,
//! "x-", "y-", "z-") or above (odd k, "x+", "y+", "z+"); the normal points into the box.
struct PlaneWalls {
  real position[6] = {0, 0, 0, 0, 0, 0};
  bool active[6] = {false, false, false, false, false, false};

  KOKKOS_INLINE_FUNCTION static int axis(int k) { return k / 2; }
  KOKKOS_INLINE_FUNCTION static real inward(int k) { return (k % 2 == 0) ? 1.0 : -1.0; }
  //! Signed distance of a point from plane k, positive inside the box.
  KOKKOS_INLINE_FUNCTION real distance(int k, const Vec3& p) const {
    const real c = axis(k) == 0 ? p.x : (axis(k) == 1 ? p.y : p.z);
    return inward(k) * (c - position[k]);
  }
  KOKKOS_INLINE_FUNCTION static Vec3 normal(int k) {
    const real s = inward(k);
    return axis(k) == 0 ? Vec3{s, 0, 0} : (axis(k) == 1 ? Vec3{0, s, 0} : Vec3{0, 0, s});
  }
};

//! Closest-point query result against a convex body.
struct BodyContact {
  Vec3 normal;    //!< unit vector from the body toward the sphere centre
  real distance;  //!< signed distance of the centre from the body surface (negative inside)
};

//! An axis-aligned box body (the stirrer bar) at one instant: bounds and rigid velocity.
struct BarState {
  Vec3 lo{0, 0, 0}, hi{0, 0, 0};
  Vec3 velocity{0, 0, 0};
  //! Faces (in PlaneWalls order: -x, +x, -y, +y, -z, +z) that lie on an active box wall (the
  //! paper's bar spans the box across z and stands on the floor): a centre inside the bar
  //! never leaves through them, since that way is the wall.
  bool face_on_wall[6] = {false, false, false, false, false, false};

  //! Marks the faces lying on (or beyond) an active plane of `planes`.
  void mark_faces_on(const PlaneWalls& planes) {
    const real lo_[3] = {lo.x, lo.y, lo.z}, hi_[3] = {hi.x, hi.y, hi.z};
    for (int a = 0; a < 3; ++a) {
      face_on_wall[2 * a] = planes.active[2 * a] && lo_[a] <= planes.position[2 * a];
      face_on_wall[2 * a + 1] = planes.active[2 * a + 1] && hi_[a] >= planes.position[2 * a + 1];
    }
  }

  // Plain comparisons: fmin/fmax are out-of-line library calls on the host.
  KOKKOS_INLINE_FUNCTION static real clamp(real v, real a, real b) { return v < a ? a : (v > b ? b : v); }

  //! Cheap bounding test: false means a sphere of radius r at p cannot touch the box.
  KOKKOS_INLINE_FUNCTION bool may_touch(const Vec3& p, real r) const {
    return p.x + r > lo.x && p.x - r < hi.x && p.y + r > lo.y && p.y - r < hi.y && p.z + r > lo.z && p.z - r < hi.z;
  }

  //! Closest point on the box to p: faces, edges and corners alike (clamping), or, for p
  //! inside, the face of least penetration among those not lying on a wall.
  KOKKOS_FORCEINLINE_FUNCTION BodyContact closest(const Vec3& p) const {
    const Vec3 q{clamp(p.x, lo.x, hi.x), clamp(p.y, lo.y, hi.y), clamp(p.z, lo.z, hi.z)};
    const Vec3 d = p - q;
    const real d2 = norm2(d);
    if (d2 > 0) {
      const real len = Kokkos::Experimental::sqrt(d2);
      return {(1.0 / len) * d, len};
    }
    // Inside: the nearest face gives the way out.
    const real gaps[6] = {p.x - lo.x, hi.x - p.x, p.y - lo.y, hi.y - p.y, p.z - lo.z, hi.z - p.z};
    int best = -1;
    for (int k = 0; k < 6; ++k)
      if (!face_on_wall[k] && (best < 0 || gaps[k] < gaps[best])) best = k;
    if (best < 0) best = 0;  // every face on a wall: a bar filling the box, no way out
    const real s = (best % 2 == 0) ? -1.0 : 1.0;
    const int a = best / 2;
    const Vec3 n = a == 0 ? Vec3{s, 0, 0} : (a == 1 ? Vec3{0, s, 0} : Vec3{0, 0, s});
    return {n, -gaps[best]};
  }
};

//! Prescribed motion of the bar: its left face moves as a triangle wave along x,
//! from start_x to start_x + stroke in half a period and back.
struct BarMotion {
  Vec3 size{0, 0, 0};    //!< extent along x, y, z
  Vec3 origin{0, 0, 0};  //!< lower corner at t = 0 (the leftmost position)
  real stroke = 0;       //!< travel along x [m]
  real period = 1;       //!< full back-and-forth period [s]

  //! Where the schedule puts the left face at time t, as an offset from origin.x along x, and
  //! its velocity there.
  struct Scheduled {
    real offset = 0;
    real speed = 0;
  };
  Scheduled schedule(real t, bool moving) const {
    Scheduled s;
    const real half = 0.5 * period;
    const real u = stroke / half;
    // A period too short to hold a finite speed (an absurd input, e.g. 1e-320 s) leaves the bar
    // at its start; so does a time of more than 2^53 periods, which has no fraction left.
    if (moving && stroke > 0 && std::isfinite(u)) {
      const real cycles = t / period;
      const real phase = (std::isfinite(cycles) ? cycles - std::trunc(cycles) : 0.0) * period;
      if (phase < half) {
        s.offset = u * phase;
        s.speed = u;
      } else {
        s.offset = stroke - u * (phase - half);
        s.speed = -u;
      }
    }
    return s;
  }
  //! The bar with its left face at origin.x + offset, moving at `speed` along x.
  BarState placed(real offset, real speed) const {
    BarState s;
    s.lo = {origin.x + offset, origin.y, origin.z};
    s.hi = {origin.x + offset + size.x, origin.y + size.y, origin.z + size.z};
    s.velocity = {speed, 0, 0};
    return s;
  }
  //! The bar where the schedule puts it (the rigid drive).
  BarState at(real t, bool moving) const {
    const Scheduled s = schedule(t, moving);
    return placed(s.offset, s.speed);
  }
};

}  // namespace granmix
