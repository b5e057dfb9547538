#pragma once
//! Each particle's force and torque after contact_forces, summed in a fixed order: gravity,
//! what its own contacts left it (its row, partners in increasing id), the box's plane walls
//! and, when the scene has one, the stirrer bar (computed here: most particles touch none, and
//! a branch-free test skips them), then what it received as a partner (its reverse row, owners
//! in increasing id). One thread per particle writes only that particle's force, torque and
//! wall histories: no atomics, bitwise independent of the backend and the thread count.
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
  //! Per particle, a bit per wall slot that holds history (mark_wall_history): the skip test
  //! reads one int instead of the 21 history values.
  Kokkos::View<int*, mem> wall_slots_held;
  VecView<mem> force, torque;
  GuardViews<mem> guard;
  ForceParams p;

  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    const real mi = mass(i);
    Vec3 f = mi * p.gravity;
    Vec3 t{0, 0, 0};
    const auto& own = list.owner_result;
    for (int c = list.row_start(i); c < list.row_start(i + 1); ++c) {
      f = f + Vec3{own(c, 0), own(c, 1), own(c, 2)};
      t = t + Vec3{own(c, 3), own(c, 4), own(c, 5)};
    }
    walls(i, mi, f, t);
    const auto& r = list.received;
    for (int m = list.rev_start(i); m < list.rev_start(i + 1); ++m) {
      f = f - Vec3{r(m, 0), r(m, 1), r(m, 2)};
      t = t + Vec3{r(m, 3), r(m, 4), r(m, 5)};
    }
    store(force, i, f);
    store(torque, i, t);
  }

  //! The plane walls and the bar, in slot order.
  KOKKOS_FORCEINLINE_FUNCTION void walls(const int i, const real mi, Vec3& f, Vec3& t) const {
    const Vec3 xi = load(x, i);
    const real ri = radius(i);
    // Most particles touch no wall and carry no wall history: one branch-free test finds
    // them, and they skip the per-slot work below (which would do nothing for them).
    real plane_h[kPlaneSlots];
    bool touching = false;
    for (int s = 0; s < kPlaneSlots; ++s) {
      plane_h[s] = p.planes.active[s] ? ri - p.planes.distance(s, xi) : 0.0;
      touching |= plane_h[s] > 0;
    }
    bool near_bar = false;
    if constexpr (WithBar) near_bar = p.bar.may_touch(xi, ri);
    if (!(touching || near_bar || wall_slots_held(i) != 0)) return;
    const Vec3 vi = load(v, i), wi = load(w, i);
    const Vec3 still{0, 0, 0};
    int held = 0;
    for (int s = 0; s < kPlaneSlots; ++s) {
      if (!p.planes.active[s]) continue;
      held |= wall_contact(i, s, plane_h[s], PlaneWalls::normal(s), still, vi, wi, ri, mi, f, t) << s;
    }
    if constexpr (WithBar) {
      if (near_bar) {
        const BodyContact b = p.bar.closest(xi);
        held |= wall_contact(i, kBarSlot, ri - b.distance, b.normal, p.bar.velocity, vi, wi, ri, mi, f, t) << kBarSlot;
      } else {
        wall_contact(i, kBarSlot, 0.0, Vec3{0, 0, 0}, p.bar.velocity, vi, wi, ri, mi, f, t);  // clears the slot
      }
    }
    wall_slots_held(i) = held;
  }

  //! A contact of particle i with a rigid body moving at body_velocity; slot is its wall-history
  //! slot. Returns whether the slot holds history afterwards.
  KOKKOS_FORCEINLINE_FUNCTION int wall_contact(const int i, const int slot, const real h, const Vec3& n,
                                                const Vec3& body_velocity, const Vec3& vi, const Vec3& wi, const real ri,
                                                const real mi, Vec3& f, Vec3& t) const {
    if (h <= 0) {
      // Erase on separation; skip the stores when already clear (the common case).
      if (wall_history(i, slot, 0) != 0 || wall_history(i, slot, 1) != 0 || wall_history(i, slot, 2) != 0)
        for (int d = 0; d < 3; ++d) wall_history(i, slot, d) = 0.0;
      return 0;
    }
    guard.check_overlap(gid(i), h, ri, p.guard_body_overlap);
    const Vec3 lever = -(ri - 0.5 * h) * n;
    const Vec3 v_rel = (vi + cross(wi, lever)) - body_velocity;
    Vec3 delta{wall_history(i, slot, 0), wall_history(i, slot, 1), wall_history(i, slot, 2)};
    const ContactForce c = evaluate_contact<Normal>(p.wall, h, n, ri, mi, v_rel, delta, p.dt);
    wall_history(i, slot, 0) = delta.x;
    wall_history(i, slot, 1) = delta.y;
    wall_history(i, slot, 2) = delta.z;
    f = f + c.force;
    t = t + cross(lever, c.tangential);
    return delta.x != 0 || delta.y != 0 || delta.z != 0;
  }
};

//! Sets the bits of wall_slots_held from the wall histories (after the state was set or
//! reordered).
template <class ExecSpace>
void mark_wall_history(const ExecSpace& space, const WallHistoryView<typename ExecSpace::memory_space>& wall_history,
                       const Kokkos::View<int*, typename ExecSpace::memory_space>& wall_slots_held) {
  Kokkos::parallel_for(
      "granmix::MarkWallHistory", Kokkos::RangePolicy<ExecSpace>(space, 0, wall_history.extent(0)), KOKKOS_LAMBDA(const int i) {
        int held = 0;
        for (int s = 0; s < kWallSlots; ++s)
          held |= (wall_history(i, s, 0) != 0 || wall_history(i, s, 1) != 0 || wall_history(i, s, 2) != 0) << s;
        wall_slots_held(i) = held;
      });
}

}  // namespace granmix
