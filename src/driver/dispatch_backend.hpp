#pragma once
//! From a Backend chosen at run time to the Kokkos execution space a template runs on.
#include "driver/backend.hpp"

#include <Kokkos_Core.hpp>

#include <type_traits>

namespace granmix {

//! f(ExecSpace()) on the backend's execution space: Kokkos::Cuda for Backend::cuda and
//! Kokkos::OpenMP for Backend::openmp when Kokkos has them, else Kokkos::Serial. Returns what f
//! returns.
template <class F>
decltype(auto) dispatch_backend(Backend backend, F&& f) {
#ifdef KOKKOS_ENABLE_CUDA
  if (backend == Backend::cuda) return f(Kokkos::Cuda());
#endif
#ifdef KOKKOS_ENABLE_OPENMP
  if (backend == Backend::openmp) return f(Kokkos::OpenMP());
#else
  (void)backend;
#endif
  return f(Kokkos::Serial());
}

//! The name of an execution space as --backend spells it.
template <class ExecSpace>
const char* backend_name() {
#ifdef KOKKOS_ENABLE_CUDA
  if (std::is_same_v<ExecSpace, Kokkos::Cuda>) return "cuda";
#endif
  return std::is_same_v<ExecSpace, Kokkos::Serial> ? "serial" : "openmp";
}

}  // namespace granmix
