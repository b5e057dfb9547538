#pragma once
//! Basic types shared by every granmix kernel: the small 3-vector, index types and View aliases.
#include <Kokkos_Core.hpp>

#include <cstdint>
#include <type_traits>

namespace granmix {

using real = double;
using GlobalId = std::int64_t;

//! A 3-vector for kernel-local arithmetic (never stored in Views). R is double, or a SIMD
//! pack of doubles (simd.hpp) when a kernel computes several contacts at once: the same
//! operations in the same order, lane by lane.
template <class R>
struct Vec3T {
  R x, y, z;
};
using Vec3 = Vec3T<real>;

template <class R>
KOKKOS_FORCEINLINE_FUNCTION Vec3T<R> operator+(const Vec3T<R>& a, const Vec3T<R>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class R>
KOKKOS_FORCEINLINE_FUNCTION Vec3T<R> operator-(const Vec3T<R>& a, const Vec3T<R>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class R>
KOKKOS_FORCEINLINE_FUNCTION Vec3T<R> operator-(const Vec3T<R>& a) {
  return {-a.x, -a.y, -a.z};
}
template <class R>
KOKKOS_FORCEINLINE_FUNCTION Vec3T<R> operator*(const R& s, const Vec3T<R>& a) {
  return {s * a.x, s * a.y, s * a.z};
}
//! A plain double times a vector of packs: the double is broadcast to every lane.
template <class R, class = std::enable_if_t<!std::is_same_v<R, real>>>
KOKKOS_FORCEINLINE_FUNCTION Vec3T<R> operator*(real s, const Vec3T<R>& a) {
  return R(s) * a;
}
template <class R>
KOKKOS_FORCEINLINE_FUNCTION R dot(const Vec3T<R>& a, const Vec3T<R>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class R>
KOKKOS_FORCEINLINE_FUNCTION Vec3T<R> cross(const Vec3T<R>& a, const Vec3T<R>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class R>
KOKKOS_FORCEINLINE_FUNCTION R norm2(const Vec3T<R>& a) {
  return dot(a, a);
}

//! Per-particle vector field: one field per quantity (structure of arrays), the three
//! components of a particle side by side. A contact reads a partner's x, v and w: with the
//! components together that is one or two cache lines per field instead of three, and the
//! Gear pass reads each field of a run of particles as one stream (12 for the Gear-6 state,
//! not 36).
template <class MemSpace>
using VecView = Kokkos::View<real* [3], Kokkos::LayoutRight, MemSpace>;
template <class MemSpace>
using ScalarView = Kokkos::View<real*, MemSpace>;
template <class MemSpace>
using GidView = Kokkos::View<GlobalId*, MemSpace>;

template <class V>
KOKKOS_INLINE_FUNCTION Vec3 load(const V& v, int i) {
  return {v(i, 0), v(i, 1), v(i, 2)};
}
template <class V>
KOKKOS_INLINE_FUNCTION void store(const V& v, int i, const Vec3& a) {
  v(i, 0) = a.x;
  v(i, 1) = a.y;
  v(i, 2) = a.z;
}

}  // namespace granmix
