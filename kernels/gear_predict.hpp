#pragma once
//! Gear predictor: Taylor-advances every stored derivative by one step, and reduces the
//! largest squared displacement since the last neighbor build (the skin criterion), so the
//! step loop needs one reduction and no separate pass.
#include <granmix/gear.hpp>
#include <granmix/particles.hpp>
#include <granmix/simd.hpp>

#include <kernels/integrator_chunk.hpp>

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

//! The six values of the vector fields at flat offsets j .. j + width(R) - 1: a VecView is a
//! row of three components per particle (LayoutRight), so offset 3 i + d is component d of
//! particle i, and a run of consecutive particles is one contiguous stream per field.
template <class R, class Mem>
KOKKOS_FORCEINLINE_FUNCTION GearColumnT<R> load_column(const ParticleStore<Mem>& s, bool rotation, int j) {
  const VecView<Mem>* f[6];
  gear_fields(s, rotation, f);
  GearColumnT<R> c;
  for (int k = 0; k < 6; ++k) c.q[k] = simd::Ops<R>::load(f[k]->data() + j);
  return c;
}
template <class R, class Mem>
KOKKOS_FORCEINLINE_FUNCTION void store_column(const ParticleStore<Mem>& s, bool rotation, int j,
                                              const GearColumnT<R>& c) {
  const VecView<Mem>* f[6];
  gear_fields(s, rotation, f);
  for (int k = 0; k < 6; ++k) simd::Ops<R>::store(f[k]->data() + j, c.q[k]);
}

template <class ExecSpace>
struct GearPredict {
  using mem = typename ExecSpace::memory_space;
  ParticleStore<mem> s;
  VecView<mem> x_at_build;
  GearFactors g;
  int n;

  template <class R>
  KOKKOS_FORCEINLINE_FUNCTION void values(const GearFactors& gl, const int j, const real* x_built, real* u2) const {
    // u2: where value j's squared displacement goes (one entry per lane).
    using Ops = simd::Ops<R>;
    GearColumnT<R> t = load_column<R>(s, false, j), r = load_column<R>(s, true, j);
    gear_predict_column(t, gl);
    gear_predict_column(r, gl);
    store_column<R>(s, false, j, t);
    store_column<R>(s, true, j, r);
    const R u = t.q[0] - Ops::load(x_built + j);
    Ops::store(u2, u * u);
  }

  KOKKOS_INLINE_FUNCTION void operator()(const int chunk, real& max_disp2) const {
    const real disp2 = start_chunk<ExecSpace>(*this, g, x_at_build.data(), chunk);
    if (disp2 > max_disp2) max_disp2 = disp2;
  }
};

//! Predicts all particles; returns the largest squared displacement since x_at_build.
template <class ExecSpace>
real gear_predict(const ExecSpace& space, const ParticleStore<typename ExecSpace::memory_space>& s,
                  const VecView<typename ExecSpace::memory_space>& x_at_build, const GearFactors& g) {
  real max_disp2 = 0;
  Kokkos::parallel_reduce("granmix::GearPredict",
                          Kokkos::RangePolicy<ExecSpace>(space, 0, step_chunks<ExecSpace>(s.size())),
                          GearPredict<ExecSpace>{s, x_at_build, g, s.size()}, Kokkos::Max<real>(max_disp2));
  return max_disp2;
}

}  // namespace granmix
