#pragma once
//! Particle-particle contacts, each computed once, by its owner (the particle with the
//! smaller global id): the force on the owner, the torques on both, and the updated
//! tangential history, written to the contact's slot. No particle's force is touched here;
//! gather_forces sums the slots per particle in a fixed order (no atomics).
#include <granmix/force_params.hpp>
#include <granmix/neighbor_list.hpp>
#include <granmix/particles.hpp>

namespace granmix {

template <class ExecSpace, class Normal>
struct PairForces {
  using mem = typename ExecSpace::memory_space;
  VecView<mem> x, v, w;
  ScalarView<mem> radius, mass;
  GidView<mem> gid;
  NeighborList<mem> list;
  GuardViews<mem> guard;
  ContactParams params;
  real dt, guard_overlap;

  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    const ContactParams pp = params;  // local: history stores (doubles) could alias a member
    const real step = dt;
    const Vec3 xi = load(x, i), vi = load(v, i), wi = load(w, i);
    const real ri = radius(i), mi = mass(i);
    for (int k = 0; k < list.count(i); ++k) {
      const int j = list.partner(i, k);
      const real rj = radius(j);
      const Vec3 xij = xi - load(x, j);
      const real dist2 = norm2(xij);
      const real sum_r = ri + rj;
      if (dist2 >= sum_r * sum_r) {
        for (int d = 0; d < 9; ++d) list.pair_result(i, k, d) = 0.0;
        if (list.history(i, k, 0) != 0 || list.history(i, k, 1) != 0 || list.history(i, k, 2) != 0)
          list.history(i, k, 0) = list.history(i, k, 1) = list.history(i, k, 2) = 0.0;
        continue;
      }
      const real dist = Kokkos::Experimental::sqrt(dist2);
      const Vec3 n = (1.0 / dist) * xij;
      const real h = sum_r - dist;
      const real r_eff = reduced(ri, rj);
      guard.check_overlap(gid(i), h, r_eff, guard_overlap);
      // Both levers reach the same contact point, the middle of the overlap.
      const Vec3 lever_i = -(ri - 0.5 * h) * n;
      const Vec3 lever_j = (rj - 0.5 * h) * n;
      const Vec3 v_rel = (vi + cross(wi, lever_i)) - (load(v, j) + cross(load(w, j), lever_j));
      Vec3 delta{list.history(i, k, 0), list.history(i, k, 1), list.history(i, k, 2)};
      const ContactForce c = evaluate_contact<Normal>(pp, h, n, r_eff, reduced(mi, mass(j)), v_rel, delta, step);
      store3(list.history, i, k, 0, delta);
      store3(list.pair_result, i, k, 0, c.force);
      store3(list.pair_result, i, k, 3, cross(lever_i, c.tangential));
      store3(list.pair_result, i, k, 6, cross(lever_j, -c.tangential));
    }
  }

  template <class V>
  KOKKOS_INLINE_FUNCTION static void store3(const V& view, int i, int k, int at, const Vec3& a) {
    view(i, k, at) = a.x;
    view(i, k, at + 1) = a.y;
    view(i, k, at + 2) = a.z;
  }
};

}  // namespace granmix
