//! make_snapshot / make_store: sorting by id and the conversion to row-major arrays.
#include "io_test_support.hpp"

#include <io/snapshot.hpp>

#include <gtest/gtest.h>

namespace granmix::iotest {
namespace {

TEST(Snapshot, SortsByIdAndIsRowMajor) {
  const int n = 37;
  auto store = synthetic_store(n, 2);
  ASSERT_NE(store.gid(0), 11) << "the synthetic store should be shuffled";
  const Snapshot snap = make_snapshot(1.5, store);
  EXPECT_EQ(snap.t, 1.5);
  ASSERT_EQ(snap.size(), static_cast<std::size_t>(n));
  ASSERT_EQ(snap.x.size(), 3u * n);
  for (int k = 0; k < n; ++k) {
    const std::size_t row = static_cast<std::size_t>(k);
    EXPECT_EQ(snap.id[row], 3 * k + 11);
    EXPECT_EQ(snap.x[3 * row + 0], k + 0.25);
    EXPECT_EQ(snap.x[3 * row + 1], 2.0 * k);
    EXPECT_EQ(snap.x[3 * row + 2], -3.0 * k);
    EXPECT_EQ(snap.v[3 * row + 1], 2.0);
    EXPECT_EQ(snap.w[3 * row + 0], 0.25 * k);
    EXPECT_EQ(snap.r[row], 0.001 * (1 + k % 3));
  }
}

TEST(Snapshot, MakeStoreRoundTrips) {
  const Snapshot snap = make_snapshot(0.0, synthetic_store(10, 1));
  auto store = make_store(snap);
  ASSERT_EQ(store.size(), 10);
  const Snapshot again = make_snapshot(0.0, store);
  EXPECT_EQ(again.x, snap.x);
  EXPECT_EQ(again.v, snap.v);
  EXPECT_EQ(again.w, snap.w);
  EXPECT_EQ(again.r, snap.r);
  EXPECT_EQ(again.id, snap.id);
  EXPECT_EQ(store.mass(3), 0.0);  // not carried by a snapshot
}

TEST(Snapshot, EmptyStore) {
  const Snapshot snap = make_snapshot(0.0, HostParticles(0));
  EXPECT_EQ(snap.size(), 0u);
  EXPECT_TRUE(snap.x.empty());
}

}  // namespace
}  // namespace granmix::iotest
