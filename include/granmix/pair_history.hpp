#pragma once
//! The particle-particle tangential history as a host copy keyed by particle ids, as the
//! engine exports and imports it (checkpoints, restarts).
#include <granmix/types.hpp>

#include <vector>

namespace granmix {

//! One row per contact (owner: the smaller id).
struct PairHistory {
  std::vector<GlobalId> owner, partner;
  std::vector<real> delta;  //!< 3 per row
};

}  // namespace granmix
