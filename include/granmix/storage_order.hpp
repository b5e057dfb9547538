#pragma once
//! The orders in which the engine can store its particles between list builds.
//!
//! The contact kernel reads each contact's partner by storage index and the force gather reads
//! the partners' results, so the nearer in memory the particles that touch, the fewer cache
//! lines a step streams. Storing by cell keeps each cell's particles together; a space-filling
//! curve (space_filling_curve.hpp) also keeps cells that are neighbours in space near in memory
//! along all three axes, where the flat cell index keeps x neighbours adjacent but puts y
//! neighbours nx cells and z neighbours nx * ny cells apart. The state after N steps does not
//! depend on the storage order (every force sum runs in id order), so the choice changes speed
//! only.

namespace granmix {

enum class StorageOrder {
  kept,     //!< never reordered: the order of the initial state
  cells,    //!< by flat cell index (x fastest, then y, then z)
  morton,   //!< along Morton's Z-order curve over the cells
  hilbert,  //!< along Hilbert's curve over the cells
};

}  // namespace granmix
