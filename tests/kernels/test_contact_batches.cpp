// The batched contact kernels (SIMD packs of the build's width) against the width-1 reference
// path, bitwise: every output of every particle contact (history, what the owner and the
// partner receive, guard trips) and of every wall and bar contact (history, result, guard
// trips), on stirred polydisperse beds through rebuilds, with contacts in every lane position
// and partial last batches.
#include "backend.hpp"
#include "helpers.hpp"

#include <kernels/contact_forces.hpp>
#include <kernels/wall_contacts.hpp>

#include <gtest/gtest.h>

#include <cstring>
#include <set>

using namespace granmix;
using namespace granmix::test;

namespace {

EngineConfig stirred_box(real rmin) {
  EngineConfig c = paper_config();
  box_walls(c, {0, 0, 0}, {0.12, 0.4, 0.08});
  c.has_bar = true;
  c.bar.size = {0.03, 0.04, 0.08};
  c.bar.origin = {0.02, 0.02, 0};  // gaps to the floor and the end walls wider than a particle
  c.bar.stroke = 0.04;
  c.bar.period = 0.32;  // 0.25 m/s: the bar shoves the bed, which keeps contacts forming and breaking
  c.skin = 0.5 * rmin;
  c.guard_overlap = 2.0;
  return c;
}

//! The first `rows` rows of two Views, bitwise (every column; the padded tail of a contact
//! array past the list's contacts is scratch that only the wider packs write).
template <class V>
bool bitwise_equal(const V& a, const V& b, int rows) {
  auto ha = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), a);
  auto hb = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), b);
  if (ha.extent(0) != hb.extent(0) || static_cast<int>(ha.extent(0)) < rows) return false;
  for (int r = 0; r < rows; ++r)
    for (int k = 0; k < static_cast<int>(ha.extent(1)); ++k)
      if (std::memcmp(&ha(r, k), &hb(r, k), sizeof(ha(r, k))) != 0) return false;
  return true;
}
template <class V>
bool bitwise_equal(const V& a, const V& b) {
  auto ha = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), a);
  auto hb = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), b);
  return ha.span() == hb.span() && std::memcmp(ha.data(), hb.data(), ha.span() * sizeof(*ha.data())) == 0;
}

//! A copy of the list whose outputs (history, owner_result, received) are separate allocations.
template <class Mem>
NeighborList<Mem> with_own_outputs(const NeighborList<Mem>& list) {
  NeighborList<Mem> l = list;
  l.history = decltype(l.history)("history", list.history.extent(0));
  l.owner_result = decltype(l.owner_result)("owner_result", list.owner_result.extent(0));
  l.received = decltype(l.received)("received", list.received.extent(0));
  Kokkos::deep_copy(l.history, list.history);
  return l;
}

//! A copy of the store sharing every field but the wall history, and a copy of the wall list
//! with its own results: what the wall kernel writes.
template <class Mem>
std::pair<ParticleStore<Mem>, WallList<Mem>> with_own_wall_outputs(const ParticleStore<Mem>& s,
                                                                   const WallList<Mem>& walls) {
  ParticleStore<Mem> c = s;
  c.wall_history = WallHistoryView<Mem>("wall_history", s.size());
  Kokkos::deep_copy(c.wall_history, s.wall_history);
  WallList<Mem> w = walls;
  w.result = decltype(w.result)("result", walls.result.extent(0));
  return {c, w};
}

//! A guard with a clear record whose overlap limits are pair (particle contacts) and body
//! (walls and bar).
template <class Mem>
DeviceGuard<Mem> fresh_guard(real pair, real body) {
  GuardLimits limits;
  limits.pair_overlap = pair;
  limits.body_overlap = body;
  return DeviceGuard<Mem>::make(limits);
}

}  // namespace

TEST(ContactBatches, EqualScalarPathBitwiseThroughRebuilds) {
  on_backend([](auto space) {
    using Space = decltype(space);
    using mem = typename Space::memory_space;
    using Pack = simd::PackFor<Space>;
    constexpr int W = simd::width<Pack>;
    std::set<int> touching_lanes, touching_wall_lanes, touching_slots;
    int partial_batches = 0, partial_wall_batches = 0, checks = 0, guard_trips = 0, wall_guard_trips = 0;
    // Radius ratio 2 at the paper's dt, and ratio 10 at a dt that resolves the smallest
    // particles' contacts (t_c of r = 0.8 mm is about 5e-5 s).
    struct Case {
      real rmax, ratio, dt;
      std::int64_t collapse_steps;
      unsigned seeds;
    };
#ifdef __SANITIZE_ADDRESS__
    // The instrumented build (.ci/sanitize) checks memory on one bed per ratio: six times
    // as many steps took five minutes there.
    constexpr unsigned kSeeds[2] = {1, 1};
#else
    constexpr unsigned kSeeds[2] = {3, 2};
#endif
    for (const Case k : {Case{0.008, 2.0, 1e-5, 12000, kSeeds[0]}, Case{0.008, 10.0, 4e-6, 40000, kSeeds[1]}}) {
      for (unsigned seed = 1; seed <= k.seeds; ++seed) {
        const real rmin = k.rmax / k.ratio;
        EngineConfig c = stirred_box(rmin);
        c.dt = k.dt;
        Simulation<Space> sim(
            c, make_store(lattice_bed(300, rmin, k.rmax, {0, 0.065, 0}, {0.12, 0.4, 0.08}, seed, 0.3), 700));
        sim.advance(k.collapse_steps);  // the bed falls onto the floor and around the bar
        sim.reset_clock(0);             // the bar starts from its start position, as after settling
        sim.set_bar_moving(true);
        for (int round = 0; round < 6; ++round) {
          sim.advance(500);  // stirring: rebuilds between the checks
          const auto& s = sim.device_state();
          const NeighborList<mem> list = sim.neighbor_list();
          auto batched = with_own_outputs(list), scalar = with_own_outputs(list);
          // A tight guard limit on one of the rounds: the rare path reports the same trips.
          const real limit = round == 3 ? 0.005 : c.guard_overlap;
          auto guard_b = fresh_guard<mem>(limit, kGuardOff), guard_s = fresh_guard<mem>(limit, kGuardOff);
          contact_forces<Space, HookeNormal, Pack>(space, s.x, s.v, s.w, s.radius, s.gid, batched, guard_b, c.particle,
                                                   c.dt);
          contact_forces<Space, HookeNormal, double>(space, s.x, s.v, s.w, s.radius, s.gid, scalar, guard_s, c.particle,
                                                     c.dt);
          space.fence();
          ASSERT_TRUE(bitwise_equal(batched.history, scalar.history, list.contacts))
              << "seed " << seed << " round " << round;
          ASSERT_TRUE(bitwise_equal(batched.owner_result, scalar.owner_result, list.contacts))
              << "seed " << seed << " round " << round;
          ASSERT_TRUE(bitwise_equal(batched.received, scalar.received, list.contacts))
              << "seed " << seed << " round " << round;
          ASSERT_TRUE(bitwise_equal(guard_b.flags, guard_s.flags));
          ASSERT_TRUE(bitwise_equal(guard_b.offender, guard_s.offender));
          ASSERT_TRUE(bitwise_equal(guard_b.worst_overlap, guard_s.worst_overlap));
          int flags = 0;
          Kokkos::deep_copy(flags, guard_s.flags);
          guard_trips += flags != 0;
          // Hertz on the same contacts (its elastic law has a square root of its own).
          auto hertz_b = with_own_outputs(list), hertz_s = with_own_outputs(list);
          guard_b.limits.pair_overlap = guard_s.limits.pair_overlap = c.guard_overlap;
          contact_forces<Space, HertzNormal, Pack>(space, s.x, s.v, s.w, s.radius, s.gid, hertz_b, guard_b, c.particle,
                                                   c.dt);
          contact_forces<Space, HertzNormal, double>(space, s.x, s.v, s.w, s.radius, s.gid, hertz_s, guard_s,
                                                     c.particle, c.dt);
          space.fence();
          ASSERT_TRUE(bitwise_equal(hertz_b.history, hertz_s.history, list.contacts));
          ASSERT_TRUE(bitwise_equal(hertz_b.owner_result, hertz_s.owner_result, list.contacts));
          ASSERT_TRUE(bitwise_equal(hertz_b.received, hertz_s.received, list.contacts));
          // Coverage: touching contacts in every lane position, and partial last batches.
          auto own = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), scalar.owner_result);
          for (int k = 0; k < list.contacts; ++k)
            if (!std::signbit(own(k, 0)) || own(k, 0) != 0) touching_lanes.insert(k % W);
          partial_batches += list.contacts % W != 0;

          // The wall and bar contacts of the same state.
          const WallList<mem> walls = sim.wall_list();
          ForceParams p;
          p.wall = c.wall;
          p.planes = c.planes;
          p.bar = sim.bar_state(sim.time());
          p.dt = c.dt;
          const real body_limit = round == 3 ? 0.005 : body_overlap_limit(c.guard_overlap);
          for (const bool hertz : {false, true}) {
            auto [sb, wb] = with_own_wall_outputs(s, walls);
            auto [ss, ws] = with_own_wall_outputs(s, walls);
            auto wguard_b = fresh_guard<mem>(kGuardOff, body_limit), wguard_s = fresh_guard<mem>(kGuardOff, body_limit);
            if (hertz) {
              wall_contacts<Space, HertzNormal, Pack>(space, sb, wb, wguard_b, p);
              wall_contacts<Space, HertzNormal, double>(space, ss, ws, wguard_s, p);
            } else {
              wall_contacts<Space, HookeNormal, Pack>(space, sb, wb, wguard_b, p);
              wall_contacts<Space, HookeNormal, double>(space, ss, ws, wguard_s, p);
            }
            space.fence();
            ASSERT_TRUE(bitwise_equal(wb.result, ws.result, walls.contacts)) << "seed " << seed << " round " << round;
            auto hb = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), sb.wall_history);
            auto hs = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), ss.wall_history);
            ASSERT_EQ(std::memcmp(hb.data(), hs.data(), hb.span() * sizeof(real)), 0)
                << "wall histories, seed " << seed;
            ASSERT_TRUE(bitwise_equal(wguard_b.flags, wguard_s.flags));
            ASSERT_TRUE(bitwise_equal(wguard_b.offender, wguard_s.offender));
            ASSERT_TRUE(bitwise_equal(wguard_b.worst_overlap, wguard_s.worst_overlap));
            int wflags = 0;
            Kokkos::deep_copy(wflags, wguard_s.flags);
            wall_guard_trips += wflags != 0;
            auto res = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), ws.result);
            auto slot = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), walls.slot);
            for (int k = 0; k < walls.contacts; ++k)
              if (!std::signbit(res(k, 0)) || res(k, 0) != 0 || res(k, 1) != 0) {
                touching_wall_lanes.insert(k % W);
                touching_slots.insert(slot(k));
              }
          }
          partial_wall_batches += walls.contacts % W != 0;
          ++checks;
        }
        EXPECT_GT(sim.rebuild_count(), 6) << "the beds move: the list is rebuilt between the checks";
      }
    }
    EXPECT_EQ(checks, 6 * static_cast<int>(kSeeds[0] + kSeeds[1]));
    EXPECT_EQ(static_cast<int>(touching_lanes.size()), W) << "touching contacts in every lane of a batch";
    if (W > 1) {
      EXPECT_GT(partial_batches, 0) << "some lists end in a partial batch";
    }
    EXPECT_GT(guard_trips, 0) << "the tight limit trips: the rare path is compared too";
    EXPECT_EQ(static_cast<int>(touching_wall_lanes.size()), W) << "touching wall contacts in every lane of a batch";
    if (W > 1) {
      EXPECT_GT(partial_wall_batches, 0) << "some wall lists end in a partial batch";
    }
    EXPECT_TRUE(touching_slots.count(kBarSlot)) << "the bar touches particles";
    EXPECT_GE(static_cast<int>(touching_slots.size()), 4) << "particles touch the floor, end and side walls";
    EXPECT_GT(wall_guard_trips, 0) << "the tight wall limit trips";
  });
}
