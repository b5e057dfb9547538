// GoogleTest main for the scene tests: Kokkos must be up because beds are host Views.
#include <Kokkos_Core.hpp>
#include <gtest/gtest.h>

#include <cstdlib>

int main(int argc, char* argv[]) {
  // Without it Kokkos prints a binding warning on stdout, which CTest's test discovery
  // (--gtest_list_tests) would take for test names.
  setenv("OMP_PROC_BIND", "false", 0);
  ::testing::InitGoogleTest(&argc, argv);
  Kokkos::initialize(argc, argv);
  const int rc = RUN_ALL_TESTS();
  Kokkos::finalize();
  return rc;
}
