// A snapshot written during a run holds exactly the engine's state at that moment, and a row
// exactly its energies (in-process, Serial, driven row by row through RunJob).
#include "app_test_support.hpp"

#include <driver/observables.hpp>
#include <driver/run_job.hpp>
#include <io/reader.hpp>

#include <gtest/gtest.h>

#include <cstring>
#include <optional>

namespace granmix::apptest {
namespace {

template <class T>
bool bitwise_equal(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

void expect_same(const Snapshot& file, const Snapshot& memory) {
  EXPECT_EQ(file.t, memory.t);
  EXPECT_TRUE(bitwise_equal(file.x, memory.x));
  EXPECT_TRUE(bitwise_equal(file.v, memory.v));
  EXPECT_TRUE(bitwise_equal(file.w, memory.w));
  EXPECT_TRUE(bitwise_equal(file.r, memory.r));
  EXPECT_TRUE(bitwise_equal(file.id, memory.id));
}

TEST(SnapshotState, SnapshotsEqualTheStateInMemory) {
  const std::string dir = scratch_dir();
  RunOptions o;
  o.overrides = {"particles.count=200", "time.settle=0.02", "time.duration=0.05", "output.snapshot_interval=0.02"};
  o.output_file = dir + "/run.h5";
  RunJob<Kokkos::Serial> job(resolve_scene(o), o);
  ASSERT_EQ(job.schedule().steps_per_row, 1000);
  ASSERT_EQ(job.schedule().steps_per_snapshot, 2000);

  job.start();  // settles, then writes snapshot 0
  const Snapshot settled = make_snapshot(job.simulation().time(), job.simulation().host_state());
  EXPECT_EQ(job.settle_result().steps, 2000);
  std::optional<Snapshot> second;
  std::optional<BedEnergies> second_energies;
  std::size_t row_of_second = 0, rows = 1;
  while (!job.done()) {
    job.advance_row();
    ++rows;
    if (job.snapshots_written() == 2 && !second) {
      second = make_snapshot(job.simulation().time(), job.simulation().host_state());
      second_energies = bed_energies(job.simulation().host_state());
      row_of_second = rows - 1;
    }
  }
  job.finish();
  ASSERT_TRUE(second);
  EXPECT_EQ(second->t, 2000 * 1e-5);

  const std::string file = dir + "/run.h5";
  expect_same(read_snapshot(file, 0), settled);
  expect_same(read_snapshot(file, 1), *second);
  EXPECT_EQ(read_timeseries(file, "t")[row_of_second], second->t);
  EXPECT_EQ(read_timeseries(file, "kinetic_energy")[row_of_second], second_energies->kinetic);
  EXPECT_EQ(read_timeseries(file, "rotational_energy")[row_of_second], second_energies->rotational);
}

}  // namespace
}  // namespace granmix::apptest
