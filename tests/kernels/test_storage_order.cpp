// The storage orders: the curves' keys against independent definitions, the grid that keeps
// cells of the cutoff's size in a long domain, storage sorted along the curve after a build,
// the renewal rule, and one trajectory whatever the order.
#include "backend.hpp"
#include "helpers.hpp"

#include <granmix/space_filling_curve.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <set>

using namespace granmix;
using namespace granmix::test;

namespace {
using Cell = std::array<std::uint32_t, 3>;

//! Morton order without building a key (T. Chan's comparison): the point whose coordinate
//! differs from the other's in the highest bit decides, and at one bit level z outranks y
//! outranks x (the key puts z above y above x within each level).
bool morton_before(const Cell& p, const Cell& q) {
  auto below_in_msb = [](std::uint32_t a, std::uint32_t b) { return a < b && a < (a ^ b); };
  int axis = 2;
  std::uint32_t top = p[2] ^ q[2];
  for (int a = 1; a >= 0; --a) {
    const std::uint32_t diff = p[a] ^ q[a];
    if (below_in_msb(top, diff)) {
      top = diff;
      axis = a;
    }
  }
  return p[axis] < q[axis];
}
}  // namespace

TEST(StorageOrder, HilbertKeysVisitEveryCellOfACubeStepByFaceNeighbour) {
  for (int bits = 1; bits <= 4; ++bits) {
    const std::uint32_t n = 1u << bits;
    std::vector<Cell> at(static_cast<std::size_t>(n) * n * n, Cell{n, n, n});
    for (std::uint32_t z = 0; z < n; ++z)
      for (std::uint32_t y = 0; y < n; ++y)
        for (std::uint32_t x = 0; x < n; ++x) {
          const std::uint64_t key = hilbert_key(x, y, z, bits);
          ASSERT_LT(key, at.size()) << "bits " << bits;
          ASSERT_EQ(at[key][0], n) << "key " << key << " given twice, bits " << bits;
          at[key] = {x, y, z};
        }
    for (std::size_t k = 1; k < at.size(); ++k) {
      int step = 0;
      for (int a = 0; a < 3; ++a) step += std::abs(static_cast<int>(at[k][a]) - static_cast<int>(at[k - 1][a]));
      ASSERT_EQ(step, 1) << "from key " << k - 1 << " to " << k << ", bits " << bits;
    }
  }
}

TEST(StorageOrder, MortonKeysOrderPointsAsTheMostSignificantBitComparison) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<std::uint32_t> u(0, 1023);
  std::set<Cell> distinct;
  while (distinct.size() < 3000) distinct.insert({u(rng), u(rng), u(rng)});
  std::vector<Cell> points(distinct.begin(), distinct.end());
  std::shuffle(points.begin(), points.end(), rng);
  std::vector<Cell> by_key = points, by_comparison = points;
  std::sort(by_key.begin(), by_key.end(), [](const Cell& p, const Cell& q) {
    return morton_key(p[0], p[1], p[2], 10) < morton_key(q[0], q[1], q[2], 10);
  });
  std::sort(by_comparison.begin(), by_comparison.end(), morton_before);
  EXPECT_EQ(by_key, by_comparison);
}

TEST(StorageOrder, CellRanksArePermutationsThatFollowTheKeys) {
  const CellGrid grid = CellGrid::covering({0, 0, 0}, {0.2, 0.4, 0.2}, 0.031);
  ASSERT_EQ(grid.num_cells(), 7 * 13 * 7);  // no power of two
  for (const StorageOrder order : {StorageOrder::morton, StorageOrder::hilbert}) {
    const std::vector<int> rank = cell_ranks(grid, order);
    ASSERT_EQ(static_cast<int>(rank.size()), grid.num_cells());
    std::vector<int> cell_at(rank.size(), -1);
    for (int c = 0; c < grid.num_cells(); ++c) {
      ASSERT_GE(rank[c], 0);
      ASSERT_LT(rank[c], grid.num_cells());
      ASSERT_EQ(cell_at[rank[c]], -1) << "rank given twice";
      cell_at[rank[c]] = c;
    }
    const int bits = curve_bits(13);
    auto key = [&](int c) {
      const std::uint32_t x = c % grid.nx, y = (c / grid.nx) % grid.ny, z = c / (grid.nx * grid.ny);
      return order == StorageOrder::morton ? morton_key(x, y, z, bits) : hilbert_key(x, y, z, bits);
    };
    for (std::size_t r = 1; r < cell_at.size(); ++r) EXPECT_LT(key(cell_at[r - 1]), key(cell_at[r]));
  }
  EXPECT_TRUE(cell_ranks(grid, StorageOrder::cells).empty());
  EXPECT_TRUE(cell_ranks(grid, StorageOrder::kept).empty());
}

TEST(StorageOrder, LongDomainKeepsCellsOfTheCutoffSize) {
  // 100 paper boxes side by side along z (the benchmark's 160k bed): cells of the cutoff, 646
  // of them along z; a span just over a whole number of cutoffs (x, y) does not widen them.
  const CellGrid g = CellGrid::covering({0, 0, 0}, {0.2, 0.4, 20.0}, 0.031, CellGrid::engine_max_cells(160000));
  EXPECT_EQ(g.nx, 7);
  EXPECT_EQ(g.ny, 13);
  EXPECT_EQ(g.nz, 646);
  EXPECT_DOUBLE_EQ(1 / g.inv_edge, 0.031);
  // A cap on the total widens every axis's cells alike, and no more than the rounding up of
  // the counts needs: within 20 % of the edge of max_cells cubes that fill the box exactly.
  const CellGrid capped = CellGrid::covering({0, 0, 0}, {0.2, 0.4, 20.0}, 0.031, 10000);
  const std::int64_t total = static_cast<std::int64_t>(capped.nx) * capped.ny * capped.nz;
  EXPECT_LE(total, 10000);
  EXPECT_LE(1 / capped.inv_edge, 1.2 * std::cbrt(0.2 * 0.4 * 20.0 / 10000));
  // Cells at least the cutoff wide, and the grid covers the span along every axis.
  EXPECT_GE(1 / capped.inv_edge, 0.031);
  EXPECT_LE(0.2 * capped.inv_edge, capped.nx * (1 + 1e-12));
  EXPECT_LE(0.4 * capped.inv_edge, capped.ny * (1 + 1e-12));
  EXPECT_LE(20.0 * capped.inv_edge, capped.nz * (1 + 1e-12));
}

namespace {
EngineConfig ordered_config(StorageOrder order, real resort) {
  EngineConfig c = paper_config();
  box_walls(c, {0, 0, 0}, {0.1, 0.3, 0.1});
  c.skin = 0.001;
  c.storage_order = order;
  c.resort_disorder = resort;
  return c;
}
HostParticles falling_lattice() {
  // A lattice that falls and collapses: particles change cells from the first steps on.
  return make_store(lattice_bed(300, 0.004, 0.008, {0, 0, 0}, {0.1, 0.3, 0.1}, 8, 0.5), 700);
}
}  // namespace

TEST(StorageOrder, EveryOrderGivesTheSameTrajectory) {
  on_backend([](auto space) {
    using Space = decltype(space);
    const HostParticles bed = falling_lattice();
    Simulation<Space> reference(ordered_config(StorageOrder::kept, 0), bed);
    reference.advance(4000);
    EXPECT_EQ(reference.sort_count(), 0);
    ASSERT_GT(reference.rebuild_count(), 5);
    const Flat expected = flatten(reference.host_state());
    for (const StorageOrder order : {StorageOrder::cells, StorageOrder::morton, StorageOrder::hilbert}) {
      Simulation<Space> sim(ordered_config(order, 0), bed);
      sim.advance(4000);
      EXPECT_GT(sim.sort_count(), 2) << static_cast<int>(order);
      EXPECT_TRUE(flatten(sim.host_state()) == expected) << static_cast<int>(order);
    }
  });
}

TEST(StorageOrder, ResortDisorderOutsideZeroToOneIsRefused) {
  on_backend([](auto space) {
    using Space = decltype(space);
    const HostParticles bed = falling_lattice();
    for (const real bad : {real(-0.01), real(1.01), std::numeric_limits<real>::quiet_NaN()})
      EXPECT_THROW(Simulation<Space>(ordered_config(StorageOrder::cells, bad), bed), std::invalid_argument) << bad;
    for (const real good : {real(0), real(1)})
      EXPECT_NO_THROW(Simulation<Space>(ordered_config(StorageOrder::cells, good), bed)) << good;
  });
}

TEST(StorageOrder, AfterABuildTheStorageFollowsTheCurve) {
  on_backend([](auto space) {
    using Space = decltype(space);
    for (const StorageOrder order : {StorageOrder::cells, StorageOrder::morton, StorageOrder::hilbert}) {
      const EngineConfig c = ordered_config(order, 0);
      Simulation<Space> sim(c, falling_lattice());
      sim.advance(1500);
      sim.rebuild_now();
      const HostParticles h = sim.host_state();
      real rmax = 0;
      for (int i = 0; i < h.size(); ++i) rmax = std::max(rmax, h.radius(i));
      // The engine's grid (its cap is not reached here).
      const CellGrid grid =
          CellGrid::covering(c.grid_lo, c.grid_hi, 2 * rmax + c.skin, CellGrid::engine_max_cells(h.size()));
      const std::vector<int> rank = cell_ranks(grid, order);
      auto position = [&](int i) {
        int cx, cy, cz;
        grid.cell_of(load(h.x, i), cx, cy, cz);
        const int flat = grid.flat(cx, cy, cz);
        return rank.empty() ? flat : rank[flat];
      };
      int breaks = 0;
      for (int i = 1; i < h.size(); ++i) breaks += position(i) < position(i - 1) ? 1 : 0;
      EXPECT_EQ(breaks, 0) << static_cast<int>(order);
    }
  });
}

TEST(StorageOrder, RenewsTheOrderOnlyWhenItHasDecayedPastTheThreshold) {
  on_backend([](auto space) {
    using Space = decltype(space);
    Simulation<Space> every(ordered_config(StorageOrder::hilbert, 0), falling_lattice());
    Simulation<Space> half(ordered_config(StorageOrder::hilbert, 0.5), falling_lattice());
    Simulation<Space> first_only(ordered_config(StorageOrder::hilbert, 1), falling_lattice());
    for (auto* sim : {&every, &half, &first_only}) sim->advance(4000);
    ASSERT_GT(every.rebuild_count(), 5);
    EXPECT_EQ(first_only.sort_count(), 1);  // the first build sorts whatever the threshold
    EXPECT_GT(every.sort_count(), 2);
    EXPECT_GE(half.sort_count(), 1);
    EXPECT_LT(half.sort_count(), every.sort_count());
    EXPECT_LE(every.sort_count(), every.rebuild_count());
  });
}
