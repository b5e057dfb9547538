#pragma once
//! Total force and torque on every particle: gravity, particle-particle contacts over the
//! full neighbor list, the box's plane walls and (when the scene has one) the stirrer bar.
//! One thread per particle writes only that particle's force, torque and history rows: no
//! atomics, and a fixed summation order (gravity, partners by gid, planes, bar), so results
//! are bitwise independent of the backend and the thread count.
#include <granmix/force_params.hpp>
#include <granmix/neighbor_list.hpp>
#include <granmix/particles.hpp>
#include <granmix/walls.hpp>

namespace granmix {

template <class ExecSpace, class Normal, bool WithBar>
struct ComputeForces {
  using mem = typename ExecSpace::memory_space;
  VecView<mem> x, v, w;
  ScalarView<mem> radius, mass;
  Kokkos::View<int*, mem> count;
  Kokkos::View<int**, mem> partner;
  Kokkos::View<real** [3], mem> history;
  WallHistoryView<mem> wall_history;
  VecView<mem> force, torque;
  GidView<mem> gid;
  GuardViews<mem> guard;
  ForceParams p;

  //! Records an overlap beyond the guard fraction (a rare path: the branch is almost never taken).
  KOKKOS_INLINE_FUNCTION void check_overlap(const int i, const real ratio) const {
    if (ratio > p.guard_overlap) {
      Kokkos::atomic_fetch_or(&guard.flags(), static_cast<int>(kErrorOverlap));
      Kokkos::atomic_fetch_max(&guard.offender(2), gid(i));
      Kokkos::atomic_fetch_max(&guard.worst_overlap(), ratio);
    }
  }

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
    check_overlap(i, h / ri);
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
    // Local copies of the parameters: history stores (doubles) could otherwise alias them.
    const ContactParams pp = p.particle;
    const real dt = p.dt;
    const Vec3 xi = load(x, i), vi = load(v, i), wi = load(w, i);
    const real ri = radius(i), mi = mass(i);
    Vec3 f = mi * p.gravity;
    Vec3 t{0, 0, 0};

    for (int k = 0; k < count(i); ++k) {
      const int j = partner(i, k);
      const real rj = radius(j);
      const Vec3 xij = xi - load(x, j);
      const real dist2 = norm2(xij);
      const real sum_r = ri + rj;
      if (dist2 >= sum_r * sum_r) {
        if (history(i, k, 0) != 0 || history(i, k, 1) != 0 || history(i, k, 2) != 0)
          history(i, k, 0) = history(i, k, 1) = history(i, k, 2) = 0.0;
        continue;
      }
      const real dist = Kokkos::Experimental::sqrt(dist2);
      const Vec3 n = (1.0 / dist) * xij;
      const real h = sum_r - dist;
      const real r_eff = reduced(ri, rj);
      check_overlap(i, h / r_eff);
      const Vec3 lever_i = -(ri - 0.5 * h) * n;
      const Vec3 lever_j = (rj - 0.5 * h) * n;
      const Vec3 v_rel = (vi + cross(wi, lever_i)) - (load(v, j) + cross(load(w, j), lever_j));
      Vec3 delta{history(i, k, 0), history(i, k, 1), history(i, k, 2)};
      const ContactForce c =
          evaluate_contact<Normal>(pp, h, n, r_eff, reduced(mi, mass(j)), v_rel, delta, dt);
      history(i, k, 0) = delta.x;
      history(i, k, 1) = delta.y;
      history(i, k, 2) = delta.z;
      f = f + c.force;
      t = t + cross(lever_i, c.tangential);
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

template <class ExecSpace, class Normal, bool WithBar>
void compute_forces(const ExecSpace& space, const ParticleStore<typename ExecSpace::memory_space>& s,
                    const NeighborList<typename ExecSpace::memory_space>& list, const VecView<typename ExecSpace::memory_space>& force,
                    const VecView<typename ExecSpace::memory_space>& torque,
                    const GuardViews<typename ExecSpace::memory_space>& guard, const ForceParams& params) {
  ComputeForces<ExecSpace, Normal, WithBar> k{s.x, s.v, s.w, s.radius, s.mass, list.count, list.partner,
                                              list.history, s.wall_history, force, torque, s.gid, guard, params};
  Kokkos::parallel_for("granmix::ComputeForces", Kokkos::RangePolicy<ExecSpace>(space, 0, s.size()), k);
}

}  // namespace granmix
