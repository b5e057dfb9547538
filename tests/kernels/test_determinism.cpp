// The state after N steps is bitwise identical on Serial and on the backend under test
// (OpenMP at 1 or 2 threads when run as test.openmp1 / test.openmp2), and the in-order step
// (kernels/in_order_step.hpp) bitwise the two whole-bed launches, with any number of groups.
#include "backend.hpp"
#include "helpers.hpp"

#include <gtest/gtest.h>

using namespace granmix;
using namespace granmix::test;

namespace {

//! The paper's box, bar and a collapsed bed of 500 particles: a run full of contacts, walls and bar.
struct StirredBed {
  EngineConfig config;
  HostParticles initial;
};

StirredBed stirred_bed() {
  StirredBed b;
  EngineConfig& c = b.config;
  c = paper_config();
  box_walls(c, {0, 0, 0}, {0.2, 0.4, 0.2});
  c.has_bar = true;
  c.bar.size = {0.04, 0.05, 0.2};
  c.bar.origin = {0.03, 0, 0};
  c.bar.stroke = 0.1;
  c.bar.period = 0.2;  // 1 m/s, so the bar moves 1 cm in 1000 steps
  // Let a loose lattice collapse first (Serial), so that the compared run is full of contacts.
  b.initial =
      collapsed(c, make_store(lattice_bed(500, 0.004, 0.012, {0, 0.055, 0}, {0.2, 0.4, 0.2}, 21, 0.5), 700), 30000);
  return b;
}

template <class Space>
Flat state_after(const EngineConfig& c, const HostParticles& initial, const int steps,
                 std::size_t* histories = nullptr) {
  Simulation<Space> sim(c, initial);
  sim.set_bar_moving(true);
  sim.advance(steps);
  if (histories) *histories = sim.export_history().owner.size();
  return flatten(sim.host_state());
}

}  // namespace

TEST(Determinism, BitwiseEqualToSerialAfter1000Steps) {
  const StirredBed bed = stirred_bed();
  // The reference runs the two whole-bed launches (the GPU's step); the backend under test its
  // default, the in-order step on more than one thread.
  EngineConfig launches = bed.config;
  launches.in_order_step = false;
  const Flat expected = state_after<Kokkos::Serial>(launches, bed.initial, 1000);

  on_backend([&](auto space) {
    using Space = decltype(space);
    std::size_t histories = 0;
    EXPECT_TRUE(state_after<Space>(bed.config, bed.initial, 1000, &histories) == expected);
    EXPECT_GT(histories, 25u);  // contacts with history
  });
}

// One group (the step in storage order, nothing deferred) and many: boundaries that cut contact
// and wall batches, groups of a few chunks whose particles are nearly all deferred, both
// integrators; on Serial the groups run one after the other (a chunk finished before another
// group's contacts read it would show), on OpenMP at once.
TEST(Determinism, TheInOrderStepWithManyGroupsIsBitwiseTheTwoLaunches) {
  const StirredBed bed = stirred_bed();
  for (const TimeScheme scheme : {TimeScheme::gear6, TimeScheme::verlet}) {
    EngineConfig launches = bed.config;
    launches.scheme = scheme;
    launches.in_order_step = false;
    const Flat expected = state_after<Kokkos::Serial>(launches, bed.initial, 300);
    for (const int groups : {1, 2, 3, 7, 40}) {
      EngineConfig in_order = launches;
      in_order.in_order_step = true;
      in_order.in_order_groups = groups;
      on_backend([&](auto space) {
        using Space = decltype(space);
        EXPECT_TRUE(state_after<Space>(in_order, bed.initial, 300) == expected)
            << "groups " << groups << ", " << (scheme == TimeScheme::verlet ? "verlet" : "gear6");
      });
    }
  }
}
