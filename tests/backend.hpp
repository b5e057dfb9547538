#pragma once
// Runs a test body on the backend chosen on the command line (--backend=serial|openmp).
#include <Kokkos_Core.hpp>

#include <string>

namespace granmix::test {

//! Set by unit_test_main from --backend=...
extern std::string backend;

template <class F>
void on_backend(F&& f) {
#ifdef KOKKOS_ENABLE_OPENMP
  if (backend == "openmp") {
    f(Kokkos::OpenMP());
    return;
  }
#endif
  f(Kokkos::Serial());
}

}  // namespace granmix::test
