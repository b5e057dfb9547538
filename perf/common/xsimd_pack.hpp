#pragma once
//! xsimd 8.1 (Debian's libxsimd-dev) as a pack for the batched contact kernel, for the
//! benchmark that chose the engine's pack (include/granmix/simd.hpp): the same operations as
//! Ops<NativePack>, spelled with xsimd::batch<double> at the build's widest instruction set.
#include <granmix/simd.hpp>

#include <xsimd/xsimd.hpp>

#include <utility>

namespace granmix::simd {

using XsimdPack = xsimd::batch<double>;

template <>
struct Ops<XsimdPack> {
  using mask = XsimdPack::batch_bool_type;
  static constexpr int width = static_cast<int>(XsimdPack::size);
  //! The register as a GCC vector (xsimd 8.1 has no constructor from the lane values).
  typedef double Vector __attribute__((vector_size(sizeof(double) * XsimdPack::size)));
  template <class F, std::size_t... L>
  KOKKOS_FORCEINLINE_FUNCTION static XsimdPack make(F&& f, std::index_sequence<L...>) {
    return XsimdPack(typename XsimdPack::register_type(Vector{f(static_cast<int>(L))...}));
  }
  template <class F>
  KOKKOS_FORCEINLINE_FUNCTION static XsimdPack make(F&& f) {
    return make(f, std::make_index_sequence<XsimdPack::size>());
  }
  KOKKOS_FORCEINLINE_FUNCTION static XsimdPack load(const double* p) { return XsimdPack::load_unaligned(p); }
  KOKKOS_FORCEINLINE_FUNCTION static void store(double* p, const XsimdPack& v) { v.store_unaligned(p); }
  KOKKOS_FORCEINLINE_FUNCTION static double lane(const XsimdPack& v, int l) {
    return v.get(static_cast<std::size_t>(l));
  }
  KOKKOS_FORCEINLINE_FUNCTION static bool lane(const mask& m, int l) { return m.get(static_cast<std::size_t>(l)); }
};

KOKKOS_FORCEINLINE_FUNCTION XsimdPack select(const XsimdPack::batch_bool_type& m, const XsimdPack& a,
                                             const XsimdPack& b) {
  return xsimd::select(m, a, b);
}
KOKKOS_FORCEINLINE_FUNCTION bool any(const XsimdPack::batch_bool_type& m) { return xsimd::any(m); }
KOKKOS_FORCEINLINE_FUNCTION XsimdPack sqrt(const XsimdPack& x) { return xsimd::sqrt(x); }
KOKKOS_FORCEINLINE_FUNCTION XsimdPack fabs(const XsimdPack& x) { return xsimd::abs(x); }

}  // namespace granmix::simd
