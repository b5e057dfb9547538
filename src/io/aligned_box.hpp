#pragma once
//! An axis-aligned box [lo, hi] [m]: the domain box and the stirrer bar as a snapshot records
//! them (snapshot.hpp) and the XDMF sidecar draws them (xdmf.hpp).
#include <array>

namespace granmix {

struct AlignedBox {
  std::array<double, 3> lo{0, 0, 0}, hi{0, 0, 0};
};

}  // namespace granmix
