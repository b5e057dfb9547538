// Binning and neighbor list against brute force; history across rebuilds and reordering.
#include "backend.hpp"
#include "helpers.hpp"

#include <kernels/bin_particles.hpp>
#include <kernels/build_neighbors.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

using namespace granmix;
using namespace granmix::test;

namespace {
std::vector<Ball> random_cloud(int n, real rmin, real rmax, real box, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<real> u(0, 1);
  std::vector<Ball> b(n);
  for (auto& p : b) {
    p.r = rmin + (rmax - rmin) * u(rng);
    // Some particles outside the grid too: they must still find their neighbors.
    p.x = {box * (1.2 * u(rng) - 0.1), box * (1.2 * u(rng) - 0.1), box * (1.2 * u(rng) - 0.1)};
    p.v = p.w = {0, 0, 0};
  }
  return b;
}
}  // namespace

TEST(Neighbors, EqualsBruteForcePairSet) {
  on_backend([](auto space) {
    using Space = decltype(space);
    using mem = typename Space::memory_space;
    for (const real ratio : {3.0, 10.0}) {
      for (unsigned seed = 1; seed <= 12; ++seed) {
        const real rmax = 0.01, rmin = rmax / ratio, skin = 0.002, box = 0.15;
        const HostParticles h = make_store(random_cloud(600, rmin, rmax, box, seed), 700);
        const ParticleStore<mem> s = copy_store<mem>(h);
        CellList<mem> cells;
        const CellGrid grid = CellGrid::covering({0, 0, 0}, {box, box, box}, 2 * rmax + skin);
        bin_particles(space, cells, grid, s.x, s.size());
        NeighborList<mem> list;
        list.skin = skin;
        build_neighbors(space, list, cells, s.x, s.radius, s.mass, s.gid, s.size());
        auto row_start = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.row_start);
        auto rev_start = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.rev_start);
        auto owner = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.owner);
        auto pgid = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.partner_gid);
        auto partner = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.partner);
        auto rev_owner = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.rev_owner);
        auto partner_slot = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.partner_slot);
        auto r_eff = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.r_eff);
        auto m_eff = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.m_eff);
        ASSERT_EQ(row_start(0), 0);
        ASSERT_EQ(rev_start(0), 0);
        ASSERT_EQ(row_start(h.size()), list.contacts);
        ASSERT_EQ(rev_start(h.size()), list.contacts) << "every contact has one reverse entry";
        ASSERT_EQ(list.capacity % kContactAlign, 0);
        ASSERT_GE(list.capacity, list.contacts);

        // Half list: each pair once, in the row of its smaller id; reverse rows: the same
        // pairs seen from the larger id, pointing at the owner's contact.
        std::set<std::pair<GlobalId, GlobalId>> found, found_reverse, expected;
        std::set<int> slots;
        for (int i = 0; i < h.size(); ++i) {
          ASSERT_LE(row_start(i), row_start(i + 1));
          for (int k = row_start(i); k < row_start(i + 1); ++k) {
            found.insert({h.gid(i), pgid(k)});
            ASSERT_EQ(owner(k), i);
            ASSERT_EQ(h.gid(partner(k)), pgid(k));
            if (k > row_start(i)) {
              ASSERT_LT(pgid(k - 1), pgid(k)) << "row not sorted by gid";
            }
            // The contact writes what the partner receives into the partner's reverse row.
            const int m = partner_slot(k);
            ASSERT_GE(m, rev_start(partner(k)));
            ASSERT_LT(m, rev_start(partner(k) + 1));
            ASSERT_EQ(rev_owner(m), i) << "contact points at the wrong reverse entry";
            slots.insert(m);
            // The per-pair constants of the contact law.
            ASSERT_EQ(r_eff(k), reduced(h.radius(i), h.radius(partner(k))));
            ASSERT_EQ(m_eff(k), reduced(h.mass(i), h.mass(partner(k))));
          }
          for (int m = rev_start(i); m < rev_start(i + 1); ++m) {
            const int o = rev_owner(m);
            found_reverse.insert({h.gid(o), h.gid(i)});
            int k = row_start(o);
            while (k < row_start(o + 1) && partner(k) != i) ++k;
            ASSERT_LT(k, row_start(o + 1)) << "reverse entry's owner does not list the particle";
            ASSERT_EQ(partner_slot(k), m) << "the owner's contact points at the wrong reverse entry";
            if (m > rev_start(i)) {
              ASSERT_LT(h.gid(rev_owner(m - 1)), h.gid(o)) << "reverse row not sorted by gid";
            }
          }
          for (int j = 0; j < h.size(); ++j) {
            if (h.gid(j) <= h.gid(i)) continue;
            const real cut = h.radius(i) + h.radius(j) + skin;
            if (norm2(load(h.x, i) - load(h.x, j)) < cut * cut) expected.insert({h.gid(i), h.gid(j)});
          }
        }
        ASSERT_EQ(found_reverse, expected) << "ratio " << ratio << " seed " << seed;
        ASSERT_EQ(static_cast<int>(slots.size()), list.contacts) << "two contacts share a reverse slot";
        ASSERT_GT(expected.size(), 100u);
        ASSERT_EQ(found, expected) << "ratio " << ratio << " seed " << seed;
      }
    }
  });
}

TEST(Neighbors, CellSlicesAreDeterministic) {
  on_backend([](auto space) {
    using Space = decltype(space);
    using mem = typename Space::memory_space;
    const HostParticles h = make_store(random_cloud(2000, 0.002, 0.006, 0.1, 5), 700);
    const ParticleStore<mem> s = copy_store<mem>(h);
    CellList<mem> cells;
    const CellGrid grid = CellGrid::covering({0, 0, 0}, {0.1, 0.1, 0.1}, 0.013);
    bin_particles(space, cells, grid, s.x, s.size());
    auto p = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), cells.particles);
    auto start = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), cells.cell_start);
    auto cell = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), cells.cell_of);
    for (int c = 0; c < grid.num_cells(); ++c)
      for (int a = start(c); a < start(c + 1); ++a) {
        ASSERT_EQ(cell(p(a)), c);
        if (a > start(c)) {
          ASSERT_LT(p(a - 1), p(a));
        }
      }
    ASSERT_EQ(start(grid.num_cells()), h.size());
  });
}

namespace {
// A bed that is dense and moving, so that contacts with history exist and the list is rebuilt.
EngineConfig bed_config() {
  EngineConfig c = paper_config();
  box_walls(c, {0, 0, 0}, {0.1, 0.3, 0.1});
  c.skin = 0.001;
  return c;
}
// A collapsed, still moving polydisperse bed: many contacts with history.
HostParticles small_bed(unsigned seed, std::int64_t collapse_steps = 12000) {
  return collapsed(bed_config(), make_store(lattice_bed(300, 0.004, 0.008, {0, 0, 0}, {0.1, 0.3, 0.1}, seed, 0.5), 700),
                   collapse_steps);
}
template <class Space>
Simulation<Space> moving_bed(const EngineConfig& c, const HostParticles& bed) {
  return Simulation<Space>(c, bed);
}
}  // namespace

TEST(Neighbors, TrajectoryIndependentOfRebuildSchedule) {
  on_backend([](auto space) {
    using Space = decltype(space);
    EngineConfig c = bed_config();
    auto lazy = moving_bed<Space>(c, small_bed(3));
    c.rebuild_every_step = true;
    auto eager = moving_bed<Space>(c, small_bed(3));
    lazy.advance(3000);
    eager.advance(3000);
    EXPECT_LT(lazy.rebuild_count(), 3000 / 4);
    EXPECT_EQ(eager.rebuild_count(), 3001);
    EXPECT_TRUE(flatten(lazy.host_state()) == flatten(eager.host_state()));
    // A meaningful comparison: contacts with history exist at the end (18 with the summation
    // order of the force gather; the bed is chaotic, so the count moves with any change of order).
    EXPECT_GT(lazy.export_history().owner.size(), 10u);
  });
}

TEST(Neighbors, TrajectoryIndependentOfStorageOrder) {
  on_backend([](auto space) {
    using Space = decltype(space);
    EngineConfig c = bed_config();
    const HostParticles shuffled = small_bed(4);
    auto a = moving_bed<Space>(c, shuffled);
    // The same particles stored in a shuffled order, and never re-sorted.
    std::vector<int> order(shuffled.size());
    for (int i = 0; i < static_cast<int>(order.size()); ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), std::mt19937(11));
    HostParticles permuted(shuffled.size());
    for (int i = 0; i < shuffled.size(); ++i) {
      const int o = order[i];
      for (int d = 0; d < 3; ++d) {
        permuted.x(i, d) = shuffled.x(o, d);
        permuted.v(i, d) = shuffled.v(o, d);
        permuted.w(i, d) = shuffled.w(o, d);
        permuted.d2x(i, d) = shuffled.d2x(o, d);
        permuted.d3x(i, d) = shuffled.d3x(o, d);
        permuted.d4x(i, d) = shuffled.d4x(o, d);
        permuted.d5x(i, d) = shuffled.d5x(o, d);
        permuted.d1w(i, d) = shuffled.d1w(o, d);
        permuted.d2w(i, d) = shuffled.d2w(o, d);
        permuted.d3w(i, d) = shuffled.d3w(o, d);
        permuted.d4w(i, d) = shuffled.d4w(o, d);
        permuted.d5w(i, d) = shuffled.d5w(o, d);
        for (int k = 0; k < kWallSlots; ++k) permuted.wall_history(i, k, d) = shuffled.wall_history(o, k, d);
      }
      permuted.radius(i) = shuffled.radius(o);
      permuted.mass(i) = shuffled.mass(o);
      permuted.inertia(i) = shuffled.inertia(o);
      permuted.gid(i) = shuffled.gid(o);
    }
    c.storage_order = StorageOrder::kept;
    Simulation<Space> b(c, permuted);
    a.advance(2000);
    b.advance(2000);
    EXPECT_TRUE(flatten(a.host_state()) == flatten(b.host_state()));
  });
}

TEST(Neighbors, HistorySurvivesRebuildAndReorderingUnchanged) {
  on_backend([](auto space) {
    using Space = decltype(space);
    auto sim = moving_bed<Space>(bed_config(), small_bed(6, 30000));
    sim.advance(3000);
    auto sorted = [](const PairHistory& h) {
      std::vector<std::tuple<GlobalId, GlobalId, real, real, real>> rows;
      for (std::size_t r = 0; r < h.owner.size(); ++r)
        rows.emplace_back(h.owner[r], h.partner[r], h.delta[3 * r], h.delta[3 * r + 1], h.delta[3 * r + 2]);
      std::sort(rows.begin(), rows.end());
      return rows;
    };
    const auto before = sorted(sim.export_history());
    ASSERT_GT(before.size(), 50u);
    sim.rebuild_now();  // re-bins, re-sorts storage by cell, rebuilds and remaps
    const auto after = sorted(sim.export_history());
    EXPECT_EQ(before, after);
  });
}
