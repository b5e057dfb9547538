#pragma once
//! Gear predictor: Taylor-advances every stored derivative by one step, and reduces the
//! largest squared displacement since the last neighbor build (the skin criterion), so the
//! step loop needs one reduction and no separate pass.
#include <granmix/gear.hpp>
#include <granmix/particles.hpp>
#include <granmix/simd.hpp>

namespace granmix {

//! The six stored values of one component: the quantity and its first five derivatives, for
//! one particle (R = double) or for consecutive particles (a SIMD pack).
template <class R>
struct GearColumnT {
  R q[6];
};
using GearColumn = GearColumnT<real>;

//! Taylor step of one column in registers.
template <class R>
KOKKOS_FORCEINLINE_FUNCTION void gear_predict_column(GearColumnT<R>& c, const GearFactors& g) {
  c.q[0] = c.q[0] + (g.t1 * c.q[1] + g.t2 * c.q[2] + g.t3 * c.q[3] + g.t4 * c.q[4] + g.t5 * c.q[5]);
  c.q[1] = c.q[1] + g.t1 * c.q[2] + g.t2 * c.q[3] + g.t3 * c.q[4] + g.t4 * c.q[5];
  c.q[2] = c.q[2] + g.t1 * c.q[3] + g.t2 * c.q[4] + g.t3 * c.q[5];
  c.q[3] = c.q[3] + g.t1 * c.q[4] + g.t2 * c.q[5];
  c.q[4] = c.q[4] + g.t1 * c.q[5];
}

//! The translational (x, v, d2x..d5x) or rotational (w, d1w..d5w) fields of a store, in order.
template <class Mem>
KOKKOS_FORCEINLINE_FUNCTION void gear_fields(const ParticleStore<Mem>& s, bool rotation, const VecView<Mem>* (&f)[6]) {
  if (rotation) {
    f[0] = &s.w, f[1] = &s.d1w, f[2] = &s.d2w, f[3] = &s.d3w, f[4] = &s.d4w, f[5] = &s.d5w;
  } else {
    f[0] = &s.x, f[1] = &s.v, f[2] = &s.d2x, f[3] = &s.d3x, f[4] = &s.d4x, f[5] = &s.d5x;
  }
}

//! Component d of particles i .. i + width(R) - 1 (contiguous in a LayoutLeft column).
template <class R, class Mem>
KOKKOS_FORCEINLINE_FUNCTION GearColumnT<R> load_column(const ParticleStore<Mem>& s, bool rotation, int i, int d) {
  const VecView<Mem>* f[6];
  gear_fields(s, rotation, f);
  GearColumnT<R> c;
  for (int k = 0; k < 6; ++k) c.q[k] = simd::Ops<R>::load(&(*f[k])(i, d));
  return c;
}
template <class R, class Mem>
KOKKOS_FORCEINLINE_FUNCTION void store_column(const ParticleStore<Mem>& s, bool rotation, int i, int d, const GearColumnT<R>& c) {
  const VecView<Mem>* f[6];
  gear_fields(s, rotation, f);
  for (int k = 0; k < 6; ++k) simd::Ops<R>::store(&(*f[k])(i, d), c.q[k]);
}

template <class Mem>
KOKKOS_INLINE_FUNCTION GearColumn load_translation(const ParticleStore<Mem>& s, int i, int d) {
  return load_column<real>(s, false, i, d);
}
template <class Mem>
KOKKOS_INLINE_FUNCTION GearColumn load_rotation(const ParticleStore<Mem>& s, int i, int d) {
  return load_column<real>(s, true, i, d);
}
template <class Mem>
KOKKOS_INLINE_FUNCTION void store_translation(const ParticleStore<Mem>& s, int i, int d, const GearColumn& c) {
  store_column<real>(s, false, i, d, c);
}
template <class Mem>
KOKKOS_INLINE_FUNCTION void store_rotation(const ParticleStore<Mem>& s, int i, int d, const GearColumn& c) {
  store_column<real>(s, true, i, d, c);
}

//! The Gear kernels work on chunks of consecutive particles: within a chunk the arithmetic is
//! the same for every particle and the fields are contiguous (structure of arrays), so the
//! inner loop vectorizes on CPUs. Per particle the operations are unchanged.
constexpr int kGearChunk = 8;
KOKKOS_INLINE_FUNCTION int gear_chunks(int n) { return (n + kGearChunk - 1) / kGearChunk; }

template <class ExecSpace>
struct GearPredict {
  using mem = typename ExecSpace::memory_space;
  ParticleStore<mem> s;
  VecView<mem> x_at_build;
  GearFactors g;
  int n;

  KOKKOS_INLINE_FUNCTION void operator()(const int chunk, real& max_disp2) const {
    const GearFactors gl = g;  // local: stores to double arrays could alias a member
    const int begin = chunk * kGearChunk, end = begin + kGearChunk < n ? begin + kGearChunk : n;
    real disp2[kGearChunk] = {};
    for (int d = 0; d < 3; ++d) {
#pragma GCC ivdep
      for (int i = begin; i < end; ++i) {
        GearColumn t = load_translation(s, i, d), r = load_rotation(s, i, d);
        gear_predict_column(t, gl);
        gear_predict_column(r, gl);
        store_translation(s, i, d, t);
        store_rotation(s, i, d, r);
        const real u = t.q[0] - x_at_build(i, d);
        disp2[i - begin] += u * u;
      }
    }
    for (int l = 0; l < kGearChunk; ++l)
      if (disp2[l] > max_disp2) max_disp2 = disp2[l];
  }
};

//! Predicts all particles; returns the largest squared displacement since x_at_build.
template <class ExecSpace>
real gear_predict(const ExecSpace& space, const ParticleStore<typename ExecSpace::memory_space>& s,
                  const VecView<typename ExecSpace::memory_space>& x_at_build, const GearFactors& g) {
  real max_disp2 = 0;
  Kokkos::parallel_reduce("granmix::GearPredict", Kokkos::RangePolicy<ExecSpace>(space, 0, gear_chunks(s.size())),
                          GearPredict<ExecSpace>{s, x_at_build, g, s.size()}, Kokkos::Max<real>(max_disp2));
  return max_disp2;
}

}  // namespace granmix
