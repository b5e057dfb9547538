#pragma once
//! Packs of doubles for the batched contact kernels, and the width-1 "pack" (a plain double)
//! that the reference path and a GPU build (one contact per thread) use. The kernels are
//! written once against the few operations below; every lane does the IEEE operations of the
//! scalar path in the same order (branches become selects of values both sides computed, and
//! an expensive side is only computed when some lane needs it), so a batch gives bitwise the
//! results of the scalar path.
//!
//! The pack is GCC's std::experimental::simd (Parallelism TS 2, shipped with libstdc++ 12):
//! its native ABI follows -march (2 lanes with SSE2, 4 with AVX2, 8 with AVX-512), its
//! operators are plain vector arithmetic that -ffp-contract=off keeps unfused, and it needs no
//! extra package. Measured (perf/results/2026-12-16b/HISTORY.md, "2026-12-16 evening: whole scene
//! per kernel", and perf/results/2026-12-16c/HISTORY.md, "2026-12-16 night: std::experimental::simd
//! against xsimd 8.1"): the batched
//! contact kernel with it runs 1.3-1.9x the width-1 kernel, and the same kernel on xsimd 8.1
//! (Debian's libxsimd-dev, perf/common/xsimd_pack.hpp) runs within 3-5 % of it, the noise of
//! a rerun: both give the same AVX2 arithmetic, so the package buys nothing here. Highway's
//! model (a target chosen per function at run time) does not fit functors compiled once per
//! backend.
//!
//! A CUDA build computes with width 1 on every backend, its OpenMP and Serial ones too (granmix
//! info says so): nvcc 11.8's front end does not parse libstdc++'s <experimental/simd> (its GCC
//! vector conversions: "invalid type conversion", tried with g++-11's), and a Kokkos built with
//! CUDA refuses a translation unit that nvcc does not compile, so its host kernels cannot be
//! compiled apart by the host compiler either. The results are the same (a pack does the scalar
//! path's operations); only the CPU speed of a CUDA build is lower, and a CPU build is what CPU
//! runs use.
#include <Kokkos_Core.hpp>

#if !defined(KOKKOS_ENABLE_CUDA) && !defined(KOKKOS_ENABLE_HIP) && !defined(KOKKOS_ENABLE_SYCL) && \
    !defined(GRANMIX_SIMD_WIDTH_ONE)
#define GRANMIX_HAVE_SIMD_PACK 1
// GCC 12's _mm512_sqrt_pd passes _mm512_undefined_pd() as the pass-through operand of a
// full-mask sqrt (no lane of it is ever used), and GCC's own -Wmaybe-uninitialized reports it at
// every inlined simd sqrt: a false positive inside the library's headers, silenced for them
// only (GCC consults the diagnostic state at the warning's location, which is inside them).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <experimental/simd>
#pragma GCC diagnostic pop
#include <utility>
#endif

//! On a batch kernel's body (one batch of contacts): every call in it is inlined, the lanes'
//! generator lambdas of Ops::make and gather among them. Left to its heuristics, GCC 12 calls
//! those lambdas out of line (a call per lane and component) in some builds and not in others,
//! depending on how many other callers the batch function has in the translation unit: the
//! contact launch ran 34 or 60 ns per particle-step on the same source (one core, 1.6k), and
//! 28-29 ns flattened in both builds (perf/RESULTS.md). A GPU's device code is inlined anyway.
#if (defined(__GNUC__) || defined(__clang__)) && !defined(__CUDA_ARCH__)
#define GRANMIX_FLATTEN __attribute__((flatten))
#else
#define GRANMIX_FLATTEN
#endif

namespace granmix::simd {

//! The operations on one pack type R beyond its arithmetic and comparisons.
template <class R>
struct Ops;

//! Width 1: the reference path.
template <>
struct Ops<double> {
  using mask = bool;
  static constexpr int width = 1;
  //! A pack whose lane l is f(l).
  template <class F>
  KOKKOS_FORCEINLINE_FUNCTION static double make(F&& f) {
    return f(0);
  }
  KOKKOS_FORCEINLINE_FUNCTION static double load(const double* p) { return *p; }
  KOKKOS_FORCEINLINE_FUNCTION static void store(double* p, double v) { *p = v; }
  KOKKOS_FORCEINLINE_FUNCTION static double lane(double v, int) { return v; }
  KOKKOS_FORCEINLINE_FUNCTION static bool lane(bool m, int) { return m; }
};

KOKKOS_FORCEINLINE_FUNCTION double select(bool m, double a, double b) { return m ? a : b; }
KOKKOS_FORCEINLINE_FUNCTION bool any(bool m) { return m; }
KOKKOS_FORCEINLINE_FUNCTION double sqrt(double x) { return Kokkos::Experimental::sqrt(x); }
KOKKOS_FORCEINLINE_FUNCTION double fabs(double x) { return Kokkos::Experimental::fabs(x); }

#ifdef GRANMIX_HAVE_SIMD_PACK
namespace stdx = std::experimental;
//! The widest pack of doubles the build's instruction set has.
using NativePack = stdx::native_simd<double>;

template <>
struct Ops<NativePack> {
  using mask = NativePack::mask_type;
  static constexpr int width = static_cast<int>(NativePack::size());
  //! The pack's GCC vector type (simd converts from it).
  typedef double Vector __attribute__((vector_size(sizeof(double) * NativePack::size())));
  //! Built from a GCC vector with its lanes listed, not with simd's generator constructor:
  //! GCC does not always inline that one (measured: the contact kernel then called it four
  //! times per batch and ran 12 % slower).
  template <class F, std::size_t... L>
  KOKKOS_FORCEINLINE_FUNCTION static NativePack make(F&& f, std::index_sequence<L...>) {
    return NativePack(Vector{f(static_cast<int>(L))...});
  }
  template <class F>
  KOKKOS_FORCEINLINE_FUNCTION static NativePack make(F&& f) {
    return make(f, std::make_index_sequence<NativePack::size()>());
  }
  KOKKOS_FORCEINLINE_FUNCTION static NativePack load(const double* p) { return NativePack(p, stdx::element_aligned); }
  KOKKOS_FORCEINLINE_FUNCTION static void store(double* p, const NativePack& v) { v.copy_to(p, stdx::element_aligned); }
  KOKKOS_FORCEINLINE_FUNCTION static double lane(const NativePack& v, int l) { return v[l]; }
  KOKKOS_FORCEINLINE_FUNCTION static bool lane(const mask& m, int l) { return m[l]; }
};

KOKKOS_FORCEINLINE_FUNCTION NativePack select(const NativePack::mask_type& m, const NativePack& a,
                                              const NativePack& b) {
  NativePack r = b;
  stdx::where(m, r) = a;
  return r;
}
KOKKOS_FORCEINLINE_FUNCTION bool any(const NativePack::mask_type& m) { return stdx::any_of(m); }
KOKKOS_FORCEINLINE_FUNCTION NativePack sqrt(const NativePack& x) { return stdx::sqrt(x); }
KOKKOS_FORCEINLINE_FUNCTION NativePack fabs(const NativePack& x) { return stdx::abs(x); }

//! The pack a kernel on this execution space computes with.
template <class ExecSpace>
using PackFor = NativePack;
#else
template <class ExecSpace>
using PackFor = double;
#endif

template <class R>
using Mask = typename Ops<R>::mask;
template <class R>
constexpr int width = Ops<R>::width;

}  // namespace granmix::simd
