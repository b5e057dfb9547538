#pragma once
//! The Kokkos backend a run executes on, the Kokkos session around it, and `granmix info`.
#include <ostream>
#include <string>

namespace granmix {

//! cuda: the CUDA build's device (Kokkos::Cuda), its host spaces beside it.
enum class Backend { serial, openmp, cuda };

const char* to_string(Backend b);
//! "serial", "openmp" or "cuda"; throws InputError (key "--backend") for any other name or for
//! a backend this Kokkos was built without.
Backend parse_backend(const std::string& name);
bool backend_available(Backend b);
//! CUDA when Kokkos has it (a GPU build runs on its GPU unless told otherwise), else OpenMP
//! when Kokkos has it, else Serial.
Backend default_backend();

//! In a CUDA build, throws InputError (one line) when the machine has no usable GPU: Kokkos 3.4
//! initializes every backend it was built with, so nothing of such a build runs without one.
//! Nothing in a CPU build. KokkosSession calls it first; a program that starts Kokkos itself
//! (the kernel tests) calls it before.
void require_gpu_of_a_cuda_build();

//! The granmix version (the CMake project version).
const char* granmix_version();
//! KOKKOS_VERSION as "major.minor.patch".
std::string kokkos_version();

//! Kokkos::initialize ... Kokkos::finalize as a scope: every View must die before it does.
//! Applies the process-wide settings first (flush-to-zero; OMP_PROC_BIND=false unless the
//! user set it, which silences Kokkos's binding warning and lets the OS place threads on a
//! shared machine). A CUDA build needs a GPU whatever the backend (Kokkos 3.4 initializes
//! every backend it was built with): without one it throws InputError, one line that says
//! so. threads > 0 is passed as --kokkos-threads=N (the only spelling Kokkos 3.4 knows) and
//! checked against the concurrency Kokkos actually runs. If Kokkos is already initialized
//! (tests), the session uses it and finalizes nothing.
class KokkosSession {
 public:
  KokkosSession(Backend backend, int threads);
  ~KokkosSession();
  KokkosSession(const KokkosSession&) = delete;
  KokkosSession& operator=(const KokkosSession&) = delete;

  Backend backend() const { return backend_; }
  //! Threads of the chosen backend (1 for Serial).
  int threads() const;

 private:
  Backend backend_;
  bool owns_ = false;
};

//! Versions, backends, default backend, thread count and the GPU of a CUDA build (needs an
//! initialized Kokkos).
void print_info(std::ostream& out);

}  // namespace granmix
