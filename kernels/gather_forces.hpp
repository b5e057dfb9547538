#pragma once
//! Each particle's force and torque after the contact kernels, summed in a fixed order:
//! gravity, what its own contacts left it (its row, partners in increasing id), its wall and
//! bar contacts (its row of wall candidates, in slot order), then what it received as a
//! partner (its reverse row, owners in increasing id). One thread per particle writes only
//! that particle's force and torque: no atomics, bitwise independent of the backend and the
//! thread count.
#include <granmix/force_params.hpp>
#include <granmix/neighbor_list.hpp>
#include <granmix/particles.hpp>
#include <granmix/wall_list.hpp>

namespace granmix {

template <class ExecSpace>
struct GatherForces {
  using mem = typename ExecSpace::memory_space;
  ScalarView<mem> mass;
  NeighborList<mem> list;
  WallList<mem> walls;
  VecView<mem> force, torque;
  Vec3 gravity;

  //! The force gather as its own pass (the engine's priming step, benchmarks and tests).
  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    Vec3 f, t;
    (*this)(i, f, t);
    store(force, i, f);
    store(torque, i, t);
  }

  //! Particle i's force and torque (the force source of the fused corrector, gear_correct.hpp).
  KOKKOS_FORCEINLINE_FUNCTION void operator()(const int i, Vec3& f_out, Vec3& t_out) const {
    Vec3 f = mass(i) * gravity;
    Vec3 t{0, 0, 0};
    const auto& own = list.owner_result;
    for (int c = list.row_start(i); c < list.row_start(i + 1); ++c) {
      f = f + Vec3{own(c, 0), own(c, 1), own(c, 2)};
      t = t + Vec3{own(c, 3), own(c, 4), own(c, 5)};
    }
    const auto& wr = walls.result;
    for (int c = walls.row_start(i); c < walls.row_start(i + 1); ++c) {
      f = f + Vec3{wr(c, 0), wr(c, 1), wr(c, 2)};
      t = t + Vec3{wr(c, 3), wr(c, 4), wr(c, 5)};
    }
    const auto& r = list.received;
    for (int m = list.rev_start(i); m < list.rev_start(i + 1); ++m) {
      f = f - Vec3{r(m, 0), r(m, 1), r(m, 2)};
      t = t + Vec3{r(m, 3), r(m, 4), r(m, 5)};
    }
    f_out = f;
    t_out = t;
  }
};

}  // namespace granmix
