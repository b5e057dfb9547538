#pragma once
//! The range policy of the kernels that run every step (contacts, the fused gather and
//! corrector). Dynamic scheduling in chunks: the threads take chunks as they finish, so one
//! slowed by other load on its core does not hold the step's closing barrier while the other
//! waits (a static split leaves it half the work whatever its speed). Each index's work is
//! independent and every output has one writer (the reductions are maxima), so the schedule
//! changes no result.
#include <Kokkos_Core.hpp>

namespace granmix {

template <class ExecSpace>
using StepPolicy = Kokkos::RangePolicy<ExecSpace, Kokkos::Schedule<Kokkos::Dynamic>>;

//! Indices [0, count) in chunks of `chunk` (a few tens of chunks per thread at N = 1.6k).
template <class ExecSpace>
StepPolicy<ExecSpace> step_policy(const ExecSpace& space, const int count, const int chunk) {
  StepPolicy<ExecSpace> policy(space, 0, count);
  policy.set_chunk_size(chunk);
  return policy;
}

}  // namespace granmix
