#pragma once
//! The normal contact force law a scene chooses (contact_law.hpp has the laws themselves).
//! Free of Kokkos, so the host-only scene code (parsed by the host compiler alone in the CUDA
//! build) can name it.

namespace granmix {

enum class NormalLaw { hooke, hertz };

}  // namespace granmix
