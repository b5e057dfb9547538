// Backend selection, the Kokkos session and `granmix info`.
#include "driver/backend.hpp"

#include <granmix/runtime.hpp>
#include <granmix/simd.hpp>
#include <scene/input_error.hpp>

#include <Kokkos_Core.hpp>

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace granmix {

const char* to_string(Backend b) {
  switch (b) {
    case Backend::openmp:
      return "openmp";
    case Backend::cuda:
      return "cuda";
    default:
      return "serial";
  }
}

bool backend_available(Backend b) {
  switch (b) {
    case Backend::openmp:
#ifdef KOKKOS_ENABLE_OPENMP
      return true;
#else
      return false;
#endif
    case Backend::cuda:
#ifdef KOKKOS_ENABLE_CUDA
      return true;
#else
      return false;
#endif
    default:
      return true;
  }
}

Backend default_backend() {
  if (backend_available(Backend::cuda)) return Backend::cuda;
  return backend_available(Backend::openmp) ? Backend::openmp : Backend::serial;
}

namespace {

//! The backends this Kokkos was built with, as --backend spells them.
std::string available_backends() {
  std::string names = "serial";
  for (const Backend b : {Backend::openmp, Backend::cuda})
    if (backend_available(b)) names += std::string(", ") + to_string(b);
  return names;
}

}  // namespace

void require_gpu_of_a_cuda_build() {
#ifdef KOKKOS_ENABLE_CUDA
  int devices = 0;
  const cudaError_t status = cudaGetDeviceCount(&devices);
  if (status != cudaSuccess || devices == 0)
    throw InputError("--backend", std::string("this granmix is a CUDA build and this machine has no usable GPU (") +
                                      (status != cudaSuccess ? cudaGetErrorName(status) : "no device") +
                                      "); a CUDA build starts the GPU whatever --backend says: run a CPU build here "
                                      "(bash .ci/build)");
#endif
}

Backend parse_backend(const std::string& name) {
  Backend b;
  if (name == "serial")
    b = Backend::serial;
  else if (name == "openmp")
    b = Backend::openmp;
  else if (name == "cuda")
    b = Backend::cuda;
  else
    throw InputError("--backend", "--backend " + name + ": unknown backend (serial, openmp or cuda)");
  if (!backend_available(b))
    throw InputError("--backend", "--backend " + name + ": this granmix was built with a Kokkos without " + name +
                                      " (available: " + available_backends() + "; see `granmix info`)");
  return b;
}

const char* granmix_version() { return GRANMIX_VERSION; }

std::string kokkos_version() {
  const int v = KOKKOS_VERSION;  // e.g. 30401
  return std::to_string(v / 10000) + "." + std::to_string(v / 100 % 100) + "." + std::to_string(v % 100);
}

KokkosSession::KokkosSession(Backend backend, int threads) : backend_(backend) {
  if (!backend_available(backend)) parse_backend(to_string(backend));  // throws the message
  if (threads > 1 && backend == Backend::serial)
    throw InputError("--threads", "--threads " + std::to_string(threads) + ": the serial backend runs one thread");
  if (Kokkos::is_initialized()) return;
  require_gpu_of_a_cuda_build();
  enable_flush_to_zero();
  setenv("OMP_PROC_BIND", "false", 0);  // 0: a user's own setting wins
  std::vector<std::string> args{"granmix"};
  // Serial still starts Kokkos's OpenMP pool (host deep copies run on it): keep it at one
  // thread, or every copy pays for idle spinning threads.
  const int pool = backend == Backend::serial && backend_available(Backend::openmp) ? 1 : threads;
  if (pool > 0) args.push_back("--kokkos-threads=" + std::to_string(pool));
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  int argc = static_cast<int>(args.size());
  Kokkos::initialize(argc, argv.data());
  owns_ = true;
  if (threads > 0 && backend == Backend::openmp && this->threads() != threads) {
    const int got = this->threads();
    Kokkos::finalize();
    owns_ = false;
    throw std::runtime_error("--threads " + std::to_string(threads) + ": Kokkos runs " + std::to_string(got) +
                             " OpenMP threads instead");
  }
}

KokkosSession::~KokkosSession() {
  if (owns_) Kokkos::finalize();
}

int KokkosSession::threads() const {
#ifdef KOKKOS_ENABLE_OPENMP
  if (backend_ == Backend::openmp) return Kokkos::OpenMP().concurrency();
#endif
  return 1;
}

void print_info(std::ostream& out) {
  out << "granmix " << granmix_version() << "\n";
  out << "Kokkos " << kokkos_version() << "\n";
  out << "backends: serial";
  for (const Backend b : {Backend::openmp, Backend::cuda})
    if (backend_available(b)) out << " " << to_string(b);
  out << "\ndefault backend: " << to_string(default_backend()) << "\n";
  // The CPU backends' SIMD width (a CUDA build has width 1 on them too: include/granmix/simd.hpp).
  out << "simd width of the CPU backends: " << simd::width<simd::PackFor<Kokkos::Serial>> << " doubles\n";
#ifdef KOKKOS_ENABLE_CUDA
  cudaDeviceProp device;
  const int id = Kokkos::Cuda().cuda_device();
  if (cudaGetDeviceProperties(&device, id) == cudaSuccess)
    out << "cuda device " << id << ": " << device.name << ", compute capability " << device.major << "." << device.minor
        << ", " << device.multiProcessorCount << " multiprocessors, "
        << device.totalGlobalMem / (1024.0 * 1024.0 * 1024.0) << " GiB\n";
#endif
#ifdef KOKKOS_ENABLE_OPENMP
  out << "openmp threads: " << Kokkos::OpenMP().concurrency() << " (set with --threads N or OMP_NUM_THREADS)\n";
#else
  out << "threads: 1\n";
#endif
}

}  // namespace granmix
