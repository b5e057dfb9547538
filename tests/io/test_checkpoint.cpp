// The checkpoint's optional t = 0 positions (/t0_positions, the reference of Doucet_position):
// written and read back exactly, absent in a checkpoint without them (an older granmix's, which
// still reads), and refused when damaged.
#include "io_test_support.hpp"

#include <io/checkpoint.hpp>
#include <io/h5_util.hpp>
#include <io/io_error.hpp>

#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <string>

namespace granmix::iotest {
namespace {

//! A checkpoint of n synthetic particles that read_checkpoint accepts.
Checkpoint small_checkpoint(int n) {
  Checkpoint c;
  c.scene = "# scene";
  c.output = "run.h5";
  c.version = "test";
  c.backend = "serial";
  c.step = 10;
  c.dt = 1e-5;
  c.next_row = 2;
  c.next_snapshot = 1;
  c.last_snapshot_step = 0;
  c.steps_per_row = 10;
  c.steps_per_snapshot = 10;
  c.extent.rmin = 0.001;
  c.extent.rmax = 0.003;
  c.extent.height = 1;
  c.particles = synthetic_store(n, 0);
  for (int i = 0; i < n; ++i) {
    c.particles.mass(i) = 1e-3;
    c.particles.inertia(i) = 1e-9;
  }
  c.row_columns = {"t", "kinetic_energy"};
  c.last_row = {1e-4, 0.5};
  return c;
}

TEST(Checkpoint, HoldsTheT0PositionsWhereGiven) {
  ScratchDir dir;
  Checkpoint c = small_checkpoint(5);
  c.t0_id = {11, 14, 17, 20, 23};
  c.t0_x = {0.1, 0.2, 0.3, 1, 2, 3, 4, 5, 6, 7, 8, 9, 1e-17, -0.5, 1.0 / 3};
  write_checkpoint(dir.file("with.h5"), c);
  const Checkpoint back = read_checkpoint(dir.file("with.h5"));
  EXPECT_EQ(back.t0_id, c.t0_id);
  ASSERT_EQ(back.t0_x.size(), c.t0_x.size());
  EXPECT_EQ(std::memcmp(back.t0_x.data(), c.t0_x.data(), c.t0_x.size() * sizeof(double)), 0);

  // Without them, the group is not written and the checkpoint reads as before.
  write_checkpoint(dir.file("without.h5"), small_checkpoint(5));
  {
    h5::Handle file = h5::open_file(dir.file("without.h5"), H5F_ACC_RDONLY);
    EXPECT_FALSE(h5::link_exists(file.get(), "t0_positions"));
  }
  const Checkpoint old = read_checkpoint(dir.file("without.h5"));
  EXPECT_TRUE(old.t0_id.empty());
  EXPECT_TRUE(old.t0_x.empty());
}

TEST(Checkpoint, RefusesDamagedT0Positions) {
  ScratchDir dir;
  Checkpoint c = small_checkpoint(3);
  c.t0_id = {11, 11, 17};
  c.t0_x.assign(9, 0.5);
  write_checkpoint(dir.file("twice.h5"), c);
  try {
    read_checkpoint(dir.file("twice.h5"));
    ADD_FAILURE() << "an id given twice was read";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("/t0_positions/id"), std::string::npos) << e.what();
  }
  c.t0_id = {11, 14, 17};
  c.t0_x[4] = std::numeric_limits<double>::quiet_NaN();
  write_checkpoint(dir.file("nan.h5"), c);
  EXPECT_THROW(read_checkpoint(dir.file("nan.h5")), IoError);
  c.t0_x.resize(6);
  EXPECT_THROW(write_checkpoint(dir.file("short.h5"), c), IoError);
}

}  // namespace
}  // namespace granmix::iotest
