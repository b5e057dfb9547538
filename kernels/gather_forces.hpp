#pragma once
//! Total force and torque on every particle: gravity, then its particle contacts in
//! increasing partner id (the reverse row: partners with smaller ids, whose slots hold the
//! force on them, negated here; then its own row), then the box's plane walls and, when the
//! scene has one, the stirrer bar. One thread per particle writes only that particle's force,
//! torque and wall history: bitwise independent of the backend and the thread count.
#include <granmix/force_params.hpp>
#include <granmix/neighbor_list.hpp>
#include <granmix/particles.hpp>
#include <granmix/walls.hpp>

namespace granmix {

template <class ExecSpace, class Normal, bool WithBar>
struct GatherForces {
  using mem = typename ExecSpace::memory_space;
  VecView<mem> x, v, w;
  ScalarView<mem> radius, mass;
  GidView<mem> gid;
  NeighborList<mem> list;
  WallHistoryView<mem> wall_history;
  VecView<mem> force, torque;
  GuardViews<mem> guard;
  ForceParams p;

  //! A contact of particle i with a rigid body moving at body_velocity; slot is its wall-history slot.
  KOKKOS_INLINE_FUNCTION void wall_contact(const int i, const int slot, const real h, const Vec3& n, const Vec3& body_velocity,
                                           const Vec3& vi, const Vec3& wi, const real ri, const real mi, Vec3& f,
                                           Vec3& t) const {
    if (h <= 0) {
      // Erase on separation; skip the stores when already clear (the common case).
      if (wall_history(i, slot, 0) != 0 || wall_history(i, slot, 1) != 0 || wall_history(i, slot, 2) != 0)
        for (int d = 0; d < 3; ++d) wall_history(i, slot, d) = 0.0;
      return;
    }
    guard.check_overlap(gid(i), h, ri, p.guard_overlap);
    const Vec3 lever = -(ri - 0.5 * h) * n;
    const Vec3 v_rel = (vi + cross(wi, lever)) - body_velocity;
    Vec3 delta{wall_history(i, slot, 0), wall_history(i, slot, 1), wall_history(i, slot, 2)};
    const ContactForce c = evaluate_contact<Normal>(p.wall, h, n, ri, mi, v_rel, delta, p.dt);
    wall_history(i, slot, 0) = delta.x;
    wall_history(i, slot, 1) = delta.y;
    wall_history(i, slot, 2) = delta.z;
    f = f + c.force;
    t = t + cross(lever, c.tangential);
  }

  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    const Vec3 xi = load(x, i), vi = load(v, i), wi = load(w, i);
    const real ri = radius(i), mi = mass(i);
    Vec3 f = mi * p.gravity;
    Vec3 t{0, 0, 0};
    for (int m = 0; m < list.rev_count(i); ++m) {
      const int o = list.rev_owner(i, m), s = list.rev_slot(i, m);
      const auto& r = list.pair_result;
      f = f - Vec3{r(o, s, 0), r(o, s, 1), r(o, s, 2)};
      t = t + Vec3{r(o, s, 6), r(o, s, 7), r(o, s, 8)};
    }
    for (int k = 0; k < list.count(i); ++k) {
      const auto& r = list.pair_result;
      f = f + Vec3{r(i, k, 0), r(i, k, 1), r(i, k, 2)};
      t = t + Vec3{r(i, k, 3), r(i, k, 4), r(i, k, 5)};
    }

    const Vec3 still{0, 0, 0};
    for (int s = 0; s < kPlaneSlots; ++s) {
      if (!p.planes.active[s]) continue;
      wall_contact(i, s, ri - p.planes.distance(s, xi), PlaneWalls::normal(s), still, vi, wi, ri, mi, f, t);
    }
    if constexpr (WithBar) {
      if (p.bar.may_touch(xi, ri)) {
        const BodyContact b = p.bar.closest(xi);
        wall_contact(i, kBarSlot, ri - b.distance, b.normal, p.bar.velocity, vi, wi, ri, mi, f, t);
      } else {
        wall_contact(i, kBarSlot, 0.0, Vec3{0, 0, 0}, p.bar.velocity, vi, wi, ri, mi, f, t);  // clears the slot
      }
    }
    store(force, i, f);
    store(torque, i, t);
  }
};

}  // namespace granmix
