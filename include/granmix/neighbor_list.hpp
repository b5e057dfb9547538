#pragma once
//! Verlet neighbor list with per-contact tangential history, as a half list plus its
//! reverse index.
//!
//! Row i holds every partner j within r_i + r_j + skin whose global id is larger than i's,
//! sorted by that id: each contact appears once, is computed once (pair_forces) and owns the
//! one record of its tangential history, history(i, k). The reverse rows list, for every j,
//! the (owner, slot) pairs of the contacts in which j is the partner, sorted by the owner's
//! id. Gathering a particle's force over its reverse row, then its own row, visits its
//! partners in increasing id: a fixed summation order that depends neither on the storage
//! order nor on when the list was built. History is carried by global id into the next list
//! (remap_history), which is how it survives rebuilds and reordering.
#include <granmix/types.hpp>

namespace granmix {

template <class MemSpace>
struct NeighborList {
  Kokkos::View<int*, MemSpace> count;            //!< partners (larger gid) per particle
  Kokkos::View<int**, MemSpace> partner;         //!< local index of partner k of i
  Kokkos::View<GlobalId**, MemSpace> partner_gid;  //!< global id of partner k of i
  Kokkos::View<real** [3], MemSpace> history;    //!< tangential displacement per contact, seen from the owner
  int capacity = 0;                              //!< row capacity (high-water mark)

  Kokkos::View<int*, MemSpace> rev_count;   //!< contacts in which i is the partner
  Kokkos::View<int**, MemSpace> rev_owner;  //!< owner (local index) of reverse entry m of i
  Kokkos::View<int**, MemSpace> rev_slot;   //!< slot of that contact in the owner's row
  int rev_capacity = 0;

  //! Per-contact results of pair_forces, read by gather_forces, interleaved per slot so that
  //! a gather reads one cache line: [0..2] force on the owner, [3..5] torque on the owner,
  //! [6..8] torque on the partner.
  Kokkos::View<real** [9], MemSpace> pair_result;

  real skin = 0;  //!< added to r_i + r_j for the cutoff
};

}  // namespace granmix
