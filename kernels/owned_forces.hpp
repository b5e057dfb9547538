#pragma once
//! Every force on particle i that i computes itself, summed into force(i) and torque(i):
//! gravity, then the contacts of its half row (partners with larger global ids, in increasing
//! id: each particle contact is computed once, by its owner), then the box's plane walls and,
//! when the scene has one, the stirrer bar. For each row contact it also leaves in the
//! partner's reverse row what the partner receives (the force on the owner, negated there, and
//! the torque on the partner); gather_forces adds those afterwards. One thread per particle
//! writes only that particle's force, torque, histories and the reverse-row slots of its own
//! contacts (each slot has one owner): no atomics, bitwise independent of the backend and the
//! thread count.
#include <granmix/force_params.hpp>
#include <granmix/neighbor_list.hpp>
#include <granmix/particles.hpp>
#include <granmix/walls.hpp>

namespace granmix {

template <class ExecSpace, class Normal, bool WithBar>
struct OwnedForces {
  using mem = typename ExecSpace::memory_space;
  VecView<mem> x, v, w;
  ScalarView<mem> radius, mass;
  GidView<mem> gid;
  NeighborList<mem> list;
  WallHistoryView<mem> wall_history;
  VecView<mem> force, torque;
  GuardViews<mem> guard;
  ForceParams p;

  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    const Vec3 xi = load(x, i), vi = load(v, i), wi = load(w, i);
    const real ri = radius(i), mi = mass(i);
    Vec3 f = mi * p.gravity;
    Vec3 t{0, 0, 0};
    row_contacts(i, xi, vi, wi, ri, f, t);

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
    if (touching || near_bar || has_wall_history(i)) {
      const Vec3 still{0, 0, 0};
      for (int s = 0; s < kPlaneSlots; ++s) {
        if (!p.planes.active[s]) continue;
        wall_contact(i, s, plane_h[s], PlaneWalls::normal(s), still, vi, wi, ri, mi, f, t);
      }
      if constexpr (WithBar) {
        if (near_bar) {
          const BodyContact b = p.bar.closest(xi);
          wall_contact(i, kBarSlot, ri - b.distance, b.normal, p.bar.velocity, vi, wi, ri, mi, f, t);
        } else {
          wall_contact(i, kBarSlot, 0.0, Vec3{0, 0, 0}, p.bar.velocity, vi, wi, ri, mi, f, t);  // clears the slot
        }
      }
    }
    store(force, i, f);
    store(torque, i, t);
  }

  //! Whether any wall or bar slot of i holds a tangential displacement (branch-free).
  KOKKOS_FORCEINLINE_FUNCTION bool has_wall_history(const int i) const {
    int nonzero = 0;
    for (int s = 0; s < kWallSlots; ++s)
      for (int d = 0; d < 3; ++d) nonzero |= wall_history(i, s, d) != 0;
    return nonzero != 0;
  }

  //! The particle contacts of i's half row, added to f and t in increasing partner id.
  KOKKOS_FORCEINLINE_FUNCTION void row_contacts(const int i, const Vec3& xi, const Vec3& vi, const Vec3& wi, const real ri,
                                           Vec3& f, Vec3& t) const {
    const ContactParams pp = p.particle;  // local: history stores (doubles) could alias a member
    const real step = p.dt, limit = p.guard_overlap;
    for (int k = 0; k < list.count(i); ++k) {
      const int j = list.partner(i, k);
      const real rj = radius(j);
      const Vec3 xij = xi - load(x, j);
      const real dist2 = norm2(xij);
      const real sum_r = ri + rj;
      const int m = list.partner_slot(i, k);
      if (dist2 >= sum_r * sum_r) {
        for (int d = 0; d < kPairResultWidth; ++d) list.received(j, m, d) = 0.0;
        if (list.history(i, k, 0) != 0 || list.history(i, k, 1) != 0 || list.history(i, k, 2) != 0)
          list.history(i, k, 0) = list.history(i, k, 1) = list.history(i, k, 2) = 0.0;
        continue;
      }
      const real dist = Kokkos::Experimental::sqrt(dist2);
      const Vec3 n = (1.0 / dist) * xij;
      const real h = sum_r - dist;
      const real r_eff = list.pair_reduced(i, k, 0);
      guard.check_overlap(gid(i), h, r_eff, limit);
      // Both levers reach the same contact point, the middle of the overlap.
      const Vec3 lever_i = -(ri - 0.5 * h) * n;
      const Vec3 lever_j = (rj - 0.5 * h) * n;
      const Vec3 v_rel = (vi + cross(wi, lever_i)) - (load(v, j) + cross(load(w, j), lever_j));
      Vec3 delta{list.history(i, k, 0), list.history(i, k, 1), list.history(i, k, 2)};
      const ContactForce c = evaluate_contact<Normal>(pp, h, n, r_eff, list.pair_reduced(i, k, 1), v_rel, delta, step);
      store3(list.history, i, k, 0, delta);
      store3(list.received, j, m, 0, c.force);
      store3(list.received, j, m, 3, cross(lever_j, -c.tangential));
      f = f + c.force;
      t = t + cross(lever_i, c.tangential);
    }
  }

  //! A contact of particle i with a rigid body moving at body_velocity; slot is its wall-history slot.
  KOKKOS_FORCEINLINE_FUNCTION void wall_contact(const int i, const int slot, const real h, const Vec3& n, const Vec3& body_velocity,
                                           const Vec3& vi, const Vec3& wi, const real ri, const real mi, Vec3& f,
                                           Vec3& t) const {
    if (h <= 0) {
      // Erase on separation; skip the stores when already clear (the common case).
      if (wall_history(i, slot, 0) != 0 || wall_history(i, slot, 1) != 0 || wall_history(i, slot, 2) != 0)
        for (int d = 0; d < 3; ++d) wall_history(i, slot, d) = 0.0;
      return;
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
  }

  template <class V>
  KOKKOS_INLINE_FUNCTION static void store3(const V& view, int i, int k, int at, const Vec3& a) {
    view(i, k, at) = a.x;
    view(i, k, at + 1) = a.y;
    view(i, k, at + 2) = a.z;
  }
};

}  // namespace granmix
