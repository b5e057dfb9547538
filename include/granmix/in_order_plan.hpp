#pragma once
//! The schedule of the in-order step (kernels/in_order_step.hpp) between two list builds.
#include <granmix/types.hpp>

namespace granmix {

//! What the in-order step's threads do between two list builds (renew_in_order_plan): per group
//! its chunks and the contact batches wholly inside its particles' rows; per chunk the largest
//! owner of a contact that touches its particles, which the group's contacts must have reached
//! before it finishes the chunk (-1: a chunk that another group's contacts or a shared batch
//! touch, left to the second launch); the batches two groups share and the deferred chunks.
template <class Mem>
struct InOrderPlan {
  int groups = 0;
  Kokkos::View<int*, Mem> chunk_begin;  //!< groups + 1: group g has chunks chunk_begin(g) .. chunk_begin(g + 1) - 1
  Kokkos::View<int*, Mem> pair_begin, pair_end, wall_begin, wall_end;  //!< per group: its own batches
  Kokkos::View<int*, Mem> inner_lo, inner_hi;  //!< per group: the owners its own chunks' contacts may have
  Kokkos::View<int*, Mem> chunk_reach;         //!< per chunk: its largest touching owner, or -1 (deferred)
  Kokkos::View<int*, Mem> shared_pairs, shared_walls, deferred_chunks;
  int n_shared_pairs = 0, n_shared_walls = 0, n_deferred = 0;
};

}  // namespace granmix
