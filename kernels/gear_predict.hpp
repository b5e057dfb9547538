#pragma once
//! Gear predictor: Taylor-advances every stored derivative by one step, and reduces the
//! largest squared displacement since the last neighbor build (the skin criterion), so the
//! step loop needs one reduction and no separate pass.
#include <granmix/gear.hpp>
#include <granmix/particles.hpp>

namespace granmix {

//! The six stored values of one component: the quantity and its first five derivatives.
struct GearColumn {
  real q[6];
};

//! Taylor step of one column in registers.
KOKKOS_INLINE_FUNCTION void gear_predict_column(GearColumn& c, const GearFactors& g) {
  c.q[0] = c.q[0] + (g.t1 * c.q[1] + g.t2 * c.q[2] + g.t3 * c.q[3] + g.t4 * c.q[4] + g.t5 * c.q[5]);
  c.q[1] = c.q[1] + g.t1 * c.q[2] + g.t2 * c.q[3] + g.t3 * c.q[4] + g.t4 * c.q[5];
  c.q[2] = c.q[2] + g.t1 * c.q[3] + g.t2 * c.q[4] + g.t3 * c.q[5];
  c.q[3] = c.q[3] + g.t1 * c.q[4] + g.t2 * c.q[5];
  c.q[4] = c.q[4] + g.t1 * c.q[5];
}

template <class Mem>
KOKKOS_INLINE_FUNCTION GearColumn load_translation(const ParticleStore<Mem>& s, int i, int d) {
  return {{s.x(i, d), s.v(i, d), s.d2x(i, d), s.d3x(i, d), s.d4x(i, d), s.d5x(i, d)}};
}
template <class Mem>
KOKKOS_INLINE_FUNCTION GearColumn load_rotation(const ParticleStore<Mem>& s, int i, int d) {
  return {{s.w(i, d), s.d1w(i, d), s.d2w(i, d), s.d3w(i, d), s.d4w(i, d), s.d5w(i, d)}};
}
template <class Mem>
KOKKOS_INLINE_FUNCTION void store_translation(const ParticleStore<Mem>& s, int i, int d, const GearColumn& c) {
  s.x(i, d) = c.q[0];
  s.v(i, d) = c.q[1];
  s.d2x(i, d) = c.q[2];
  s.d3x(i, d) = c.q[3];
  s.d4x(i, d) = c.q[4];
  s.d5x(i, d) = c.q[5];
}
template <class Mem>
KOKKOS_INLINE_FUNCTION void store_rotation(const ParticleStore<Mem>& s, int i, int d, const GearColumn& c) {
  s.w(i, d) = c.q[0];
  s.d1w(i, d) = c.q[1];
  s.d2w(i, d) = c.q[2];
  s.d3w(i, d) = c.q[3];
  s.d4w(i, d) = c.q[4];
  s.d5w(i, d) = c.q[5];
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
