// The kernel suite's hooks of the shared test main: --backend=serial|openmp|cuda picks the
// backend; the thread count Kokkos actually runs is printed and checked against
// --kokkos-threads=N, since Kokkos 3.4 silently ignores thread flags it does not know.
#include "backend.hpp"
#include "test_main.hpp"

#include <cstdlib>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>

granmix::Backend granmix::test::backend = granmix::Backend::serial;

namespace {

std::string backend_option = "serial";
int expected_threads = 0;

int read_options(int argc, char** argv) {
  for (int a = 1; a < argc; ++a) {
    if (std::strncmp(argv[a], "--backend=", 10) == 0) backend_option = argv[a] + 10;
    if (std::strncmp(argv[a], "--kokkos-threads=", 17) == 0) expected_threads = std::atoi(argv[a] + 17);
  }
  try {
    granmix::require_gpu_of_a_cuda_build();  // a CUDA build's suite needs a GPU whatever the backend
  } catch (const std::exception& e) {
    std::cerr << "granmix tests: " << e.what() << "\n";
    return 2;
  }
  return -1;
}

bool check_backend() {
  using namespace granmix;
  try {
    test::backend = parse_backend(backend_option);
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return false;
  }
  if (test::backend != Backend::openmp) {
    std::cout << "granmix tests: backend " << to_string(test::backend) << "\n";
    return true;
  }
  const int threads = dispatch_backend(test::backend, [](auto space) { return space.concurrency(); });
  std::cout << "granmix tests: backend openmp, " << threads << " thread(s)\n";
  if (expected_threads > 0 && threads != expected_threads) {
    std::cerr << "expected " << expected_threads << " OpenMP threads, Kokkos runs " << threads << "\n";
    return false;
  }
  return true;
}

[[maybe_unused]] const bool hooked = granmix::test::set_main_hooks({read_options, check_backend});

}  // namespace
