#pragma once
//! Gear corrector: the difference between the accelerations from the forces at the predicted
//! state and the predicted accelerations corrects every stored derivative.
#include <granmix/gear.hpp>
#include <granmix/particles.hpp>

namespace granmix {

template <class ExecSpace>
struct GearCorrect {
  using mem = typename ExecSpace::memory_space;
  ParticleStore<mem> s;
  VecView<mem> force, torque;
  Kokkos::View<int, mem> error;
  GearFactors g;

  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    const real inv_m = 1.0 / s.mass(i), inv_i = 1.0 / s.inertia(i);
    bool finite = true;
    for (int d = 0; d < 3; ++d) {
      const real da = force(i, d) * inv_m - s.d2x(i, d);
      s.x(i, d) += g.gx[0] * da;
      s.v(i, d) += g.gx[1] * da;
      s.d2x(i, d) += g.gx[2] * da;
      s.d3x(i, d) += g.gx[3] * da;
      s.d4x(i, d) += g.gx[4] * da;
      s.d5x(i, d) += g.gx[5] * da;

      const real dw = torque(i, d) * inv_i - s.d1w(i, d);
      s.w(i, d) += g.gw[0] * dw;
      s.d1w(i, d) += g.gw[1] * dw;
      s.d2w(i, d) += g.gw[2] * dw;
      s.d3w(i, d) += g.gw[3] * dw;
      s.d4w(i, d) += g.gw[4] * dw;
      s.d5w(i, d) += g.gw[5] * dw;
      // x - x is NaN for NaN and Inf alike.
      finite = finite && (s.x(i, d) - s.x(i, d) == 0) && (s.v(i, d) - s.v(i, d) == 0) && (s.w(i, d) - s.w(i, d) == 0);
    }
    if (!finite) Kokkos::atomic_fetch_or(&error(), static_cast<int>(kErrorNonFinite));
  }
};

template <class ExecSpace>
void gear_correct(const ExecSpace& space, const ParticleStore<typename ExecSpace::memory_space>& s,
                  const VecView<typename ExecSpace::memory_space>& force, const VecView<typename ExecSpace::memory_space>& torque,
                  const Kokkos::View<int, typename ExecSpace::memory_space>& error, const GearFactors& g) {
  Kokkos::parallel_for("granmix::GearCorrect", Kokkos::RangePolicy<ExecSpace>(space, 0, s.size()),
                       GearCorrect<ExecSpace>{s, force, torque, error, g});
}

}  // namespace granmix
