// GoogleTest main of the app tests: Kokkos around the tests (the in-process runs use Serial).
#include <granmix/runtime.hpp>

#include <Kokkos_Core.hpp>
#include <gtest/gtest.h>

#include <cstdlib>

int main(int argc, char* argv[]) {
  // Without it Kokkos prints a binding warning on stdout, which CTest's test discovery
  // (--gtest_list_tests) would take for test names.
  setenv("OMP_PROC_BIND", "false", 0);
  ::testing::InitGoogleTest(&argc, argv);
  granmix::enable_flush_to_zero();
  Kokkos::initialize(argc, argv);
  const int rc = RUN_ALL_TESTS();
  Kokkos::finalize();
  return rc;
}
