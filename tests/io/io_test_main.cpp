//! Test main: Kokkos around GoogleTest (ParticleStore holds Views). With
//! `--crash-child PATH FD` it instead runs the writer of the kill -9 test (a fresh process,
//! started by fork + exec so that no OpenMP or HDF5 state is shared with the parent).
#include "io_test_support.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>

int main(int argc, char** argv) {
  if (argc == 4 && std::strcmp(argv[1], "--crash-child") == 0) {
    Kokkos::initialize();
    return granmix::iotest::crash_child_main(argv[2], std::atoi(argv[3]));
  }
  Kokkos::initialize(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  const int result = RUN_ALL_TESTS();
  Kokkos::finalize();
  return result;
}
