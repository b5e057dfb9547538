#pragma once
//! Gear predictor: Taylor-advances every stored derivative by one step, and reduces the
//! largest squared displacement since the last neighbor build (the skin criterion), so the
//! step loop needs one reduction and no separate pass.
#include <granmix/gear.hpp>
#include <granmix/particles.hpp>

namespace granmix {

template <class ExecSpace>
struct GearPredict {
  using mem = typename ExecSpace::memory_space;
  ParticleStore<mem> s;
  VecView<mem> x_at_build;
  GearFactors g;

  KOKKOS_INLINE_FUNCTION void operator()(const int i, real& max_disp2) const {
    real disp2 = 0;
    for (int d = 0; d < 3; ++d) {
      const real a3 = s.d3x(i, d), a4 = s.d4x(i, d), a5 = s.d5x(i, d);
      const real a2 = s.d2x(i, d), a1 = s.v(i, d);
      s.x(i, d) += g.t1 * a1 + g.t2 * a2 + g.t3 * a3 + g.t4 * a4 + g.t5 * a5;
      s.v(i, d) = a1 + g.t1 * a2 + g.t2 * a3 + g.t3 * a4 + g.t4 * a5;
      s.d2x(i, d) = a2 + g.t1 * a3 + g.t2 * a4 + g.t3 * a5;
      s.d3x(i, d) = a3 + g.t1 * a4 + g.t2 * a5;
      s.d4x(i, d) = a4 + g.t1 * a5;

      const real b1 = s.d1w(i, d), b2 = s.d2w(i, d), b3 = s.d3w(i, d), b4 = s.d4w(i, d), b5 = s.d5w(i, d);
      s.w(i, d) += g.t1 * b1 + g.t2 * b2 + g.t3 * b3 + g.t4 * b4 + g.t5 * b5;
      s.d1w(i, d) = b1 + g.t1 * b2 + g.t2 * b3 + g.t3 * b4 + g.t4 * b5;
      s.d2w(i, d) = b2 + g.t1 * b3 + g.t2 * b4 + g.t3 * b5;
      s.d3w(i, d) = b3 + g.t1 * b4 + g.t2 * b5;
      s.d4w(i, d) = b4 + g.t1 * b5;

      const real u = s.x(i, d) - x_at_build(i, d);
      disp2 += u * u;
    }
    if (disp2 > max_disp2) max_disp2 = disp2;
  }
};

//! Predicts all particles; returns the largest squared displacement since x_at_build.
template <class ExecSpace>
real gear_predict(const ExecSpace& space, const ParticleStore<typename ExecSpace::memory_space>& s,
                  const VecView<typename ExecSpace::memory_space>& x_at_build, const GearFactors& g) {
  real max_disp2 = 0;
  Kokkos::parallel_reduce("granmix::GearPredict", Kokkos::RangePolicy<ExecSpace>(space, 0, s.size()),
                          GearPredict<ExecSpace>{s, x_at_build, g}, Kokkos::Max<real>(max_disp2));
  return max_disp2;
}

}  // namespace granmix
