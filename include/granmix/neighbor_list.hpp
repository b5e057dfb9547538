#pragma once
//! Verlet half list in compressed rows (CSR), with per-contact tangential history, the
//! per-pair constants, and the reverse rows.
//!
//! Row i (contacts row_start(i) .. row_start(i + 1) - 1) holds every partner j within
//! r_i + r_j + skin whose global id is larger than i's, sorted by that id: each contact appears
//! once, is computed once (contact_forces, in batches of the SIMD width over the flat contact
//! index) and owns the one record of its tangential history. The reverse rows list, for every
//! j, the contacts in which j is the partner, sorted by the owner's id; each contact writes
//! what its partner receives into the partner's reverse slot (received), so the force gather
//! reads one contiguous range per particle. A particle's force is summed in a fixed order:
//! gravity, its own row, walls and bar, then its reverse row (gather_forces); the order
//! depends neither on the storage order nor on when the list was built. History is carried by
//! global id into the next list (remap_history), which is how it survives rebuilds and
//! reordering.
#include <granmix/types.hpp>

namespace granmix {

//! Force on the owner [0..2], torque on the owner or partner [3..5].
constexpr int kPairResultWidth = 6;

template <class MemSpace>
struct NeighborList {
  // Per particle (n + 1 entries: the last is the total).
  Kokkos::View<int*, MemSpace> row_start;  //!< first contact of row i
  Kokkos::View<int*, MemSpace> rev_start;  //!< first reverse slot of particle i
  //! The smallest and largest owner of the contacts that touch particle i (its own row and its
  //! reverse row; i itself at least): the in-order step's schedule (kernels/in_order_step.hpp).
  Kokkos::View<int*, MemSpace> first_owner, last_owner;

  // Per contact, in row order; arrays hold `capacity` entries, a multiple of the widest SIMD
  // pack, so that a batch never reads past them (the tail lanes are masked off).
  Kokkos::View<int*, MemSpace> owner;             //!< local index of the contact's owner i
  Kokkos::View<int*, MemSpace> partner;           //!< local index of its partner j
  Kokkos::View<GlobalId*, MemSpace> partner_gid;  //!< global id of the partner
  Kokkos::View<int*, MemSpace> partner_slot;      //!< the contact's slot in the partner's reverse row
  //! Reduced radius and mass of the pair, set when the list is built: they change only with the
  //! pair, and keeping them saves the contact loop two divisions per contact and step.
  Kokkos::View<real*, MemSpace> r_eff, m_eff;
  //! Tangential displacement per contact, seen from the owner (one column per component, so a
  //! batch loads each component of consecutive contacts in one go).
  Kokkos::View<real* [3], Kokkos::LayoutLeft, MemSpace> history;
  //! What the owner receives from each contact: force [0..2], torque [3..5]; -0.0 for a contact
  //! that does not touch (adding -0.0 leaves every sum unchanged, so the gather needs no branch).
  Kokkos::View<real* [kPairResultWidth], Kokkos::LayoutLeft, MemSpace> owner_result;

  // Per reverse slot (rev_start(n) of them, plus one slot that the masked tail lanes of the
  // last batch write to).
  Kokkos::View<int*, MemSpace> rev_owner;  //!< owner (local index) of reverse entry m
  //! What the partner receives from the contact: the force on the owner [0..2] (the
  //! partner's is its negative) and the torque on the partner [3..5]; +0.0 when not touching.
  Kokkos::View<real* [kPairResultWidth], Kokkos::LayoutRight, MemSpace> received;

  int contacts = 0;  //!< number of contacts (row_start(n))
  int capacity = 0;  //!< allocated contacts (high-water mark, rounded up to kContactAlign)
  int rev_capacity = 0;
  real skin = 0;  //!< added to r_i + r_j for the cutoff
};

//! What a rebuild keeps of the old list: its rows' offsets, partner ids and histories (the
//! rest of the list is rebuilt in place).
template <class MemSpace>
struct HistoryCarry {
  Kokkos::View<int*, MemSpace> row_start;
  Kokkos::View<GlobalId*, MemSpace> partner_gid;
  Kokkos::View<real* [3], Kokkos::LayoutLeft, MemSpace> history;
  int rows = 0;  //!< particles of the old list (0: none, the first build)
};

//! Contact arrays are padded to a multiple of this (the widest pack: 8 doubles of AVX-512).
constexpr int kContactAlign = 8;

}  // namespace granmix
