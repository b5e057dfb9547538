#pragma once
//! The particle-wall candidates of a neighbor list's lifetime: every (particle, slot) pair of a
//! box plane or the bar that can touch before the next rebuild, in compressed rows by particle
//! (slots in increasing order), so that the wall contacts run in SIMD batches like the particle
//! contacts (wall_contacts.hpp) and the gather sums a particle's few wall results in slot
//! order. Most particles of a bed touch no wall and have an empty row. The tangential history
//! stays with the particle (ParticleStore::wall_history, per slot).
#include <granmix/neighbor_list.hpp>  // kContactAlign
#include <granmix/particles.hpp>
#include <granmix/walls.hpp>

namespace granmix {

template <class MemSpace>
struct WallList {
  Kokkos::View<int*, MemSpace> row_start;  //!< n + 1: particle i's candidates row_start(i) .. row_start(i + 1) - 1
  // Per candidate; `capacity` entries, a multiple of the widest SIMD pack (tail lanes masked).
  Kokkos::View<int*, MemSpace> particle;
  Kokkos::View<int*, MemSpace> slot;  //!< 0..5 the box planes, kBarSlot the bar
  //! What the particle receives: force [0..2], torque [3..5]; -0.0 when not touching (adding
  //! -0.0 leaves a sum unchanged).
  Kokkos::View<real* [6], Kokkos::LayoutLeft, MemSpace> result;
  int contacts = 0;
  int capacity = 0;
  //! The bar's lower corner when the list was built: the list holds while the bar has moved
  //! less than half the skin since (Simulation's rebuild trigger).
  Vec3 bar_lo_at_build{0, 0, 0};
};

//! The bar's candidates of one WallList by increasing particle id, the order in which the bar's
//! force is summed (kernels/bar_force.hpp).
template <class MemSpace>
struct BarOrder {
  Kokkos::View<int*, MemSpace> candidate;  //!< wall-list indices of the bar's candidates, by increasing gid
  Kokkos::View<int, MemSpace> count;
  Kokkos::View<real, MemSpace> force_x;  //!< the last sum (device side)
};

//! Whether the particle at xi with radius ri is a candidate of `slot`: within the skin of an
//! active plane, or of the bar's box (a per-axis test, a superset of the distance test). With
//! every particle and the bar moving less than half the skin before the next build, a pair
//! that is no candidate cannot touch.
KOKKOS_INLINE_FUNCTION bool wall_candidate(const PlaneWalls& planes, const BarState& bar, const bool with_bar,
                                           const int slot, const Vec3& xi, const real ri, const real skin) {
  if (slot < kPlaneSlots) return planes.active[slot] && ri - planes.distance(slot, xi) > -skin;
  return with_bar && bar.may_touch(xi, ri + skin);
}

}  // namespace granmix
