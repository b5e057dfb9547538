#pragma once
//! The particle-wall and particle-bar contacts of one step, in batches of the SIMD width over
//! the wall candidates (wall_list.hpp; one candidate per lane, width 1 on a GPU or for the
//! reference path). Each lane finds its overlap and normal on its own (a plane is a coordinate,
//! the bar a closest-point query with branches), then the contact law runs across the lanes
//! (evaluate_contact with the wall parameters, the particle's own radius and mass). Each
//! candidate writes only its own result and its particle's history slot: no atomics, bitwise
//! the scalar path's operations.
#include <granmix/contact_law.hpp>
#include <granmix/force_params.hpp>
#include <granmix/guard.hpp>
#include <granmix/simd.hpp>
#include <granmix/wall_list.hpp>

namespace granmix {

template <class ExecSpace, class Normal, class R>
struct WallContacts {
  using mem = typename ExecSpace::memory_space;
  using Ops = simd::Ops<R>;
  static constexpr int W = Ops::width;
  VecView<mem> x, v, w;
  ScalarView<mem> radius, mass;
  GidView<mem> gid;
  WallHistoryView<mem> wall_history;
  WallList<mem> list;
  DeviceGuard<mem> guard;  //!< h / r beyond guard.limits.body_overlap trips it
  ForceParams p;

  static int batches(int contacts) { return (contacts + W - 1) / W; }

  KOKKOS_INLINE_FUNCTION GRANMIX_FLATTEN void operator()(const int batch) const {
    const int c0 = batch * W;
    const int live = list.contacts - c0;  // lanes at or past it are the padded tail
    // Geometry lane by lane: overlap, normal, body velocity (zero for the planes).
    real h_l[W], n_l[3][W], u_l[3][W], r_l[W], m_l[W], hist_l[3][W];
    int i_l[W];
    for (int l = 0; l < W; ++l) {
      const int i = list.particle(c0 + l);
      const int s = list.slot(c0 + l);
      const Vec3 xi = load(x, i);
      const real ri = radius(i);
      real h;
      Vec3 n, u{0, 0, 0};
      if (s < kPlaneSlots) {
        h = ri - p.planes.distance(s, xi);
        n = PlaneWalls::normal(s);
      } else {
        const BodyContact b = p.bar.closest(xi);
        h = ri - b.distance;
        n = b.normal;
        u = p.bar.velocity;
      }
      i_l[l] = i;
      h_l[l] = l < live ? h : 0.0;  // the tail never touches
      n_l[0][l] = n.x, n_l[1][l] = n.y, n_l[2][l] = n.z;
      u_l[0][l] = u.x, u_l[1][l] = u.y, u_l[2][l] = u.z;
      r_l[l] = ri;
      m_l[l] = mass(i);
      for (int d = 0; d < 3; ++d) hist_l[d][l] = wall_history(i, s, d);
    }
    const R h = Ops::load(h_l);
    const simd::Mask<R> touching = h > 0.0;
    Vec3T<R> delta{Ops::load(hist_l[0]), Ops::load(hist_l[1]), Ops::load(hist_l[2])};
    Vec3T<R> force{R(-0.0), R(-0.0), R(-0.0)}, torque = force;
    if (simd::any(touching)) {
      const R ri = Ops::load(r_l);
      const simd::Mask<R> over = touching && h > guard.limits.body_overlap * ri;
      if (simd::any(over)) report_overlaps(i_l, over, h, ri);
      const Vec3T<R> n{Ops::load(n_l[0]), Ops::load(n_l[1]), Ops::load(n_l[2])};
      const Vec3T<R> lever = -(ri - 0.5 * h) * n;
      const Vec3T<R> vi = simd::gather<R>(v, i_l), wi = simd::gather<R>(w, i_l);
      const Vec3T<R> body{Ops::load(u_l[0]), Ops::load(u_l[1]), Ops::load(u_l[2])};
      const Vec3T<R> v_rel = (vi + cross(wi, lever)) - body;
      const ContactForceT<R> c = evaluate_contact<Normal>(p.wall, h, n, ri, Ops::load(m_l), v_rel, delta, p.dt);
      force = simd::select(touching, c.force, force);
      torque = simd::select(touching, cross(lever, c.tangential), torque);
    }
    // A wall the particle does not touch keeps no history (it restarts from zero at the next touch).
    delta = simd::select(touching, delta, Vec3T<R>{R(0.0), R(0.0), R(0.0)});
    Ops::store(&list.result(c0, 0), force.x);
    Ops::store(&list.result(c0, 1), force.y);
    Ops::store(&list.result(c0, 2), force.z);
    Ops::store(&list.result(c0, 3), torque.x);
    Ops::store(&list.result(c0, 4), torque.y);
    Ops::store(&list.result(c0, 5), torque.z);
    for (int l = 0; l < W && l < live; ++l) {
      const int i = i_l[l], s = list.slot(c0 + l);
      wall_history(i, s, 0) = Ops::lane(delta.x, l);
      wall_history(i, s, 1) = Ops::lane(delta.y, l);
      wall_history(i, s, 2) = Ops::lane(delta.z, l);
    }
  }

  //! The rare path: each lane past the overlap limit reports its particle's id.
  KOKKOS_INLINE_FUNCTION void report_overlaps(const int* index, const simd::Mask<R>& over, const R& h,
                                              const R& ri) const {
    for (int l = 0; l < W; ++l)
      if (Ops::lane(over, l))
        guard.check_overlap(gid(index[l]), Ops::lane(h, l), Ops::lane(ri, l), guard.limits.body_overlap);
  }
};

//! Launches the batched wall kernel with pack R over all candidates of `list`.
template <class ExecSpace, class Normal, class R = simd::PackFor<ExecSpace>>
void wall_contacts(const ExecSpace& space, const ParticleStore<typename ExecSpace::memory_space>& s,
                   const WallList<typename ExecSpace::memory_space>& list,
                   const DeviceGuard<typename ExecSpace::memory_space>& guard, const ForceParams& params) {
  using K = WallContacts<ExecSpace, Normal, R>;
  static_assert(kContactAlign % K::W == 0, "candidate arrays are padded to a multiple of the pack width");
  if (list.contacts == 0) return;
  Kokkos::parallel_for("granmix::WallContacts", Kokkos::RangePolicy<ExecSpace>(space, 0, K::batches(list.contacts)),
                       K{s.x, s.v, s.w, s.radius, s.mass, s.gid, s.wall_history, list, guard, params});
}

}  // namespace granmix
