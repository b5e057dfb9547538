#pragma once
//! 3-vectors of SIMD packs (Vec3T<R>, R a pack from simd.hpp or a plain double): a lane-wise
//! select, and the gather of one particle's vector per lane. Shared by the contact law and
//! the batched kernels.
#include <granmix/simd.hpp>
#include <granmix/types.hpp>

namespace granmix::simd {

//! Lane l of the result is a's where m is set, b's elsewhere.
template <class R>
KOKKOS_FORCEINLINE_FUNCTION Vec3T<R> select(const Mask<R>& m, const Vec3T<R>& a, const Vec3T<R>& b) {
  return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}

//! The vectors of the particles index[0..width(R)) of a per-particle vector field (VecView:
//! a particle's components side by side; one load per lane and component).
template <class R, class V>
KOKKOS_FORCEINLINE_FUNCTION Vec3T<R> gather(const V& view, const int* index) {
  static_assert(std::is_same_v<typename V::array_layout, Kokkos::LayoutRight>, "a particle's components are adjacent");
  const real* base = view.data();
  return {Ops<R>::make([&](const int l) { return base[3 * index[l]]; }),
          Ops<R>::make([&](const int l) { return base[3 * index[l] + 1]; }),
          Ops<R>::make([&](const int l) { return base[3 * index[l] + 2]; })};
}

}  // namespace granmix::simd
