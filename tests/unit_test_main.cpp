// GoogleTest main for the kernel tests: initializes Kokkos (which takes --kokkos-threads=N)
// and picks the backend. The thread count actually in use is printed and checked, since
// Kokkos 3.4 silently ignores thread flags it does not know.
#include "backend.hpp"

#include <granmix/runtime.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <iostream>

std::string granmix::test::backend = "serial";

int main(int argc, char* argv[]) {
  [[maybe_unused]] int expected_threads = 0;
  for (int a = 1; a < argc; ++a) {
    if (std::strncmp(argv[a], "--backend=", 10) == 0) granmix::test::backend = argv[a] + 10;
    if (std::strncmp(argv[a], "--kokkos-threads=", 17) == 0) expected_threads = std::atoi(argv[a] + 17);
  }
  ::testing::InitGoogleTest(&argc, argv);
  granmix::enable_flush_to_zero();
  Kokkos::initialize(argc, argv);
  int rc = 1;
  {
    bool ok = true;
#ifdef KOKKOS_ENABLE_OPENMP
    if (granmix::test::backend == "openmp") {
      const int threads = Kokkos::OpenMP().concurrency();
      std::cout << "granmix tests: backend openmp, " << threads << " thread(s)\n";
      if (expected_threads > 0 && threads != expected_threads) {
        std::cerr << "expected " << expected_threads << " OpenMP threads, Kokkos runs " << threads << "\n";
        ok = false;
      }
    } else
#endif
        if (granmix::test::backend != "serial") {
      std::cerr << "backend '" << granmix::test::backend << "' is not compiled into this Kokkos\n";
      ok = false;
    } else {
      std::cout << "granmix tests: backend serial\n";
    }
    if (ok) rc = RUN_ALL_TESTS();
  }
  Kokkos::finalize();
  return rc;
}
