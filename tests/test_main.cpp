// The GoogleTest main of every suite: the process-wide settings of a granmix program, then
// Kokkos around the tests (beds and particle stores are Views), with the suite's hooks
// (test_main.hpp). The settings are those of the granmix binary (KokkosSession,
// src/driver/backend.cpp), so that a suite computes in the floating-point mode of the program
// it tests:
//  - subnormals flushed to zero (granmix/runtime.hpp), before Kokkos starts the OpenMP pool,
//    whose threads inherit the mode;
//  - OMP_PROC_BIND=false unless set: without it Kokkos prints a binding warning on stdout,
//    which CTest's test discovery (--gtest_list_tests) would take for test names.
#include "test_main.hpp"

#include <granmix/runtime.hpp>

#include <Kokkos_Core.hpp>
#include <gtest/gtest.h>

#include <cstdlib>

namespace granmix::test {

namespace {
MainHooks& hooks() {
  static MainHooks h;  // a function's static: set before main from other files' initialisers
  return h;
}
}  // namespace

bool set_main_hooks(const MainHooks& h) {
  hooks() = h;
  return true;
}

}  // namespace granmix::test

int main(int argc, char* argv[]) {
  const granmix::test::MainHooks& hooks = granmix::test::hooks();
  if (hooks.start) {
    const int rc = hooks.start(argc, argv);
    if (rc >= 0) return rc;
  }
  setenv("OMP_PROC_BIND", "false", 0);  // 0: a user's own setting wins
  ::testing::InitGoogleTest(&argc, argv);
  granmix::enable_flush_to_zero();
  Kokkos::initialize(argc, argv);
  int rc = 1;
  if (!hooks.ready || hooks.ready()) rc = RUN_ALL_TESTS();
  Kokkos::finalize();
  return rc;
}
