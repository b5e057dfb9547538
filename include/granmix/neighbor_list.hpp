#pragma once
//! Verlet neighbor list with per-contact tangential history.
//!
//! Full list: particle i's row holds every partner within r_i + r_j + skin, sorted by the
//! partner's global id, so that forces are summed in an order that depends neither on the
//! storage order nor on when the list was built. history(i, k) is the tangential
//! displacement of the contact with partner(i, k); it lives with the row and is carried by
//! global id into the next list (remap_history), which is how it survives rebuilds and
//! particle reordering.
#include <granmix/types.hpp>

namespace granmix {

template <class MemSpace>
struct NeighborList {
  Kokkos::View<int*, MemSpace> count;              //!< partners per particle
  Kokkos::View<int**, MemSpace> partner;           //!< local index of partner k of i
  Kokkos::View<GlobalId**, MemSpace> partner_gid;     //!< global id of partner k of i
  Kokkos::View<real** [3], MemSpace> history;      //!< tangential displacement per slot
  int capacity = 0;                                //!< row capacity (high-water mark)
  real skin = 0;                                   //!< added to r_i + r_j for the cutoff
};

}  // namespace granmix
