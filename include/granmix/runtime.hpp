#pragma once
//! Process-wide numeric settings every granmix program applies before Kokkos::initialize.
//!
//! A bed at rest under damping drives velocities and the higher Gear derivatives toward zero
//! exponentially; within seconds of simulated time they reach the subnormal range, where x86
//! arithmetic is about a hundred times slower. Flushing subnormals to zero (FTZ/DAZ) removes
//! that cliff. It is set on the calling thread before the OpenMP pool exists: POSIX threads
//! inherit the floating-point environment of their creator, so every worker shares the mode
//! and results stay bitwise identical across backends and thread counts.
#if defined(__SSE__) || defined(__x86_64__)
#include <xmmintrin.h>
#endif

namespace granmix {

inline void enable_flush_to_zero() {
#if defined(__SSE__) || defined(__x86_64__)
  _mm_setcsr(_mm_getcsr() | 0x8040);  // FTZ (bit 15) | DAZ (bit 6)
#endif
}

}  // namespace granmix
