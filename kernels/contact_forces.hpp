#pragma once
//! The particle-particle contacts of one step, in batches of the SIMD width over the flat
//! contact index of the half list (one contact per lane, width 1 on a GPU or for the reference
//! path). For each contact: the overlap, the contact law (evaluate_contact), the advanced
//! tangential history, what the owner receives (owner_result, -0.0 when not touching) and what
//! the partner receives (its reverse slot in `received`, +0.0 when not touching). Every output
//! has exactly one writer: no atomics, bitwise independent of the backend, the thread count
//! and the pack width (each lane does the scalar path's operations in its order).
#include <granmix/contact_law.hpp>
#include <granmix/guard.hpp>
#include <granmix/neighbor_list.hpp>
#include <granmix/simd.hpp>

namespace granmix {

template <class ExecSpace, class Normal, class R>
struct ContactForces {
  using mem = typename ExecSpace::memory_space;
  using Ops = simd::Ops<R>;
  static constexpr int W = Ops::width;
  VecView<mem> x, v, w;
  ScalarView<mem> radius;
  GidView<mem> gid;
  NeighborList<mem> list;
  DeviceGuard<mem> guard;  //!< h / r_eff beyond guard.limits.pair_overlap trips it
  ContactParams law;
  real dt = 0;

  static int batches(int contacts) { return (contacts + W - 1) / W; }

  KOKKOS_INLINE_FUNCTION GRANMIX_FLATTEN void operator()(const int batch) const {
    const int c0 = batch * W;
    const int* own = &list.owner(c0);
    const int* par = &list.partner(c0);
    const R ri = Ops::make([&](const int l) { return radius(own[l]); });
    const R rj = Ops::make([&](const int l) { return radius(par[l]); });
    const Vec3T<R> xij = simd::gather<R>(x, own) - simd::gather<R>(x, par);
    const R dist2 = norm2(xij);
    const R sum_r = ri + rj;
    const int live = list.contacts - c0;  // lanes at or past it are the padded tail
    const simd::Mask<R> touching =
        Ops::make([&](const int l) { return l < live ? 1.0 : 0.0; }) > 0.5 && dist2 < sum_r * sum_r;

    Vec3T<R> delta{Ops::load(&list.history(c0, 0)), Ops::load(&list.history(c0, 1)), Ops::load(&list.history(c0, 2))};
    Vec3T<R> force{R(-0.0), R(-0.0), R(-0.0)}, torque_i = force, torque_j{R(0.0), R(0.0), R(0.0)};
    if (simd::any(touching)) {
      const R dist = simd::sqrt(dist2);
      const Vec3T<R> n = (1.0 / dist) * xij;
      const R h = sum_r - dist;
      const R r_eff = Ops::load(&list.r_eff(c0));
      const simd::Mask<R> over = touching && h > guard.limits.pair_overlap * r_eff;
      if (simd::any(over)) report_overlaps(own, over, h, r_eff);
      // Both levers reach the same contact point, the middle of the overlap.
      const Vec3T<R> lever_i = -(ri - 0.5 * h) * n;
      const Vec3T<R> lever_j = (rj - 0.5 * h) * n;
      const Vec3T<R> v_rel = (simd::gather<R>(v, own) + cross(simd::gather<R>(w, own), lever_i)) -
                             (simd::gather<R>(v, par) + cross(simd::gather<R>(w, par), lever_j));
      const ContactForceT<R> c =
          evaluate_contact<Normal>(law, h, n, r_eff, Ops::load(&list.m_eff(c0)), v_rel, delta, dt);
      force = simd::select(touching, c.force, force);
      torque_i = simd::select(touching, cross(lever_i, c.tangential), torque_i);
      torque_j = simd::select(touching, cross(lever_j, -c.tangential), torque_j);
    }
    // A pair that does not touch has no history (it restarts from zero at the next touch).
    delta = simd::select(touching, delta, Vec3T<R>{R(0.0), R(0.0), R(0.0)});
    Ops::store(&list.history(c0, 0), delta.x);
    Ops::store(&list.history(c0, 1), delta.y);
    Ops::store(&list.history(c0, 2), delta.z);
    Ops::store(&list.owner_result(c0, 0), force.x);
    Ops::store(&list.owner_result(c0, 1), force.y);
    Ops::store(&list.owner_result(c0, 2), force.z);
    Ops::store(&list.owner_result(c0, 3), torque_i.x);
    Ops::store(&list.owner_result(c0, 4), torque_i.y);
    Ops::store(&list.owner_result(c0, 5), torque_i.z);
    // The partner's share goes to its reverse slot (lanes scatter; the masked tail writes to
    // the list's spare slot). The force is the owner's: the gather subtracts it.
    const Vec3T<R> force_on_owner = simd::select(touching, force, Vec3T<R>{R(0.0), R(0.0), R(0.0)});
    for (int l = 0; l < W; ++l) {
      const int m = list.partner_slot(c0 + l);
      list.received(m, 0) = Ops::lane(force_on_owner.x, l);
      list.received(m, 1) = Ops::lane(force_on_owner.y, l);
      list.received(m, 2) = Ops::lane(force_on_owner.z, l);
      list.received(m, 3) = Ops::lane(torque_j.x, l);
      list.received(m, 4) = Ops::lane(torque_j.y, l);
      list.received(m, 5) = Ops::lane(torque_j.z, l);
    }
  }

  //! The rare path: each lane past the overlap limit reports its owner's id.
  KOKKOS_INLINE_FUNCTION void report_overlaps(const int* own, const simd::Mask<R>& over, const R& h,
                                              const R& r_eff) const {
    for (int l = 0; l < W; ++l)
      if (Ops::lane(over, l))
        guard.check_overlap(gid(own[l]), Ops::lane(h, l), Ops::lane(r_eff, l), guard.limits.pair_overlap);
  }
};

//! Launches the batched contact kernel with pack R over all contacts of `list`.
template <class ExecSpace, class Normal, class R = simd::PackFor<ExecSpace>>
void contact_forces(const ExecSpace& space, const VecView<typename ExecSpace::memory_space>& x,
                    const VecView<typename ExecSpace::memory_space>& v,
                    const VecView<typename ExecSpace::memory_space>& w,
                    const ScalarView<typename ExecSpace::memory_space>& radius,
                    const GidView<typename ExecSpace::memory_space>& gid,
                    const NeighborList<typename ExecSpace::memory_space>& list,
                    const DeviceGuard<typename ExecSpace::memory_space>& guard, const ContactParams& law, real dt) {
  using K = ContactForces<ExecSpace, Normal, R>;
  static_assert(kContactAlign % K::W == 0, "contact arrays are padded to a multiple of the pack width");
  if (list.contacts == 0) return;
  Kokkos::parallel_for("granmix::ContactForces", Kokkos::RangePolicy<ExecSpace>(space, 0, K::batches(list.contacts)),
                       K{x, v, w, radius, gid, list, guard, law, dt});
}

}  // namespace granmix
