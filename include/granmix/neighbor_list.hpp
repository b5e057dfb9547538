#pragma once
//! Verlet neighbor list with per-contact tangential history, as a half list plus its
//! reverse index.
//!
//! Row i holds every partner j within r_i + r_j + skin whose global id is larger than i's,
//! sorted by that id: each contact appears once, is computed once by its owner i
//! (owned_forces) and owns the one record of its tangential history, history(i, k). The
//! reverse rows list, for every j, the owners of the contacts in which j is the partner,
//! sorted by the owner's id; partner_slot links each contact to its reverse entry. A particle's force is summed in a fixed order: gravity,
//! its own row, walls and bar, then its reverse row (gather_forces); the order depends
//! neither on the storage order nor on when the list was built. History is carried by global
//! id into the next list (remap_history), which is how it survives rebuilds and reordering.
#include <granmix/types.hpp>

namespace granmix {

constexpr int kPairResultWidth = 6;

template <class MemSpace>
struct NeighborList {
  Kokkos::View<int*, MemSpace> count;            //!< partners (larger gid) per particle
  Kokkos::View<int**, MemSpace> partner;         //!< local index of partner k of i
  Kokkos::View<GlobalId**, MemSpace> partner_gid;  //!< global id of partner k of i
  Kokkos::View<int**, MemSpace> partner_slot;    //!< position of contact k of i in its partner's reverse row
  Kokkos::View<real** [3], MemSpace> history;    //!< tangential displacement per contact, seen from the owner
  int capacity = 0;                              //!< row capacity (high-water mark)

  Kokkos::View<int*, MemSpace> rev_count;   //!< contacts in which i is the partner
  Kokkos::View<int**, MemSpace> rev_owner;  //!< owner (local index) of reverse entry m of i
  int rev_capacity = 0;

  //! What the partner of each contact receives, in the partner's reverse row (received(j, m)
  //! for reverse entry m of j): written by the owner in owned_forces (a store, which does not
  //! stall the owner), read by gather_forces as one contiguous row (the gather's reads had
  //! been scattered over the owners' rows and were its cost). [0..2] the force on the owner
  //! (the partner's is its negative), [3..5] the torque on the partner.
  Kokkos::View<real** [kPairResultWidth], MemSpace> received;
  //! Reduced radius [0] and mass [1] of each slot's pair, set when the row is filled: they
  //! change only with the pair, and two divisions per contact and step were a measured share
  //! of the contact loop (the divider is its bottleneck).
  Kokkos::View<real** [2], MemSpace> pair_reduced;

  real skin = 0;  //!< added to r_i + r_j for the cutoff
};

}  // namespace granmix
