#pragma once
//! The schedule of the in-order step (kernels/in_order_step.hpp) between two list builds.
#include <granmix/types.hpp>

namespace granmix {

//! What the in-order step's threads do between two list builds (renew_in_order_plan): per group
//! its chunks, the contact batches wholly inside its particles' rows, and the owner range
//! [inner_lo, inner_hi) within which a chunk's touching owners must lie for the group to
//! finish it; the batches two groups share and the chunks left to the second launch.
template <class Mem>
struct InOrderPlan {
  int groups = 0;
  Kokkos::View<int*, Mem> chunk_begin;  //!< groups + 1: group g has chunks chunk_begin(g) .. chunk_begin(g + 1) - 1
  Kokkos::View<int*, Mem> pair_begin, pair_end, wall_begin, wall_end;  //!< per group: its own batches
  Kokkos::View<int*, Mem> inner_lo, inner_hi;                          //!< per group
  Kokkos::View<int*, Mem> shared_pairs, shared_walls, deferred_chunks;
  int n_shared_pairs = 0, n_shared_walls = 0, n_deferred = 0;
};

}  // namespace granmix
