// The state after N steps is bitwise identical on Serial and on the backend under test
// (OpenMP at 1 or 2 threads when run as test.openmp1 / test.openmp2).
#include "backend.hpp"
#include "helpers.hpp"

#include <gtest/gtest.h>

using namespace granmix;
using namespace granmix::test;

TEST(Determinism, BitwiseEqualToSerialAfter1000Steps) {
  EngineConfig c = paper_config();
  box_walls(c, {0, 0, 0}, {0.2, 0.4, 0.2});
  c.has_bar = true;
  c.bar.size = {0.04, 0.05, 0.2};
  c.bar.origin = {0.03, 0, 0};
  c.bar.stroke = 0.1;
  c.bar.period = 0.2;  // 1 m/s, so the bar moves 1 cm in 1000 steps
  // Let a loose lattice collapse first (Serial), so that the compared run is full of contacts.
  const HostParticles initial =
      collapsed(c, make_store(lattice_bed(500, 0.004, 0.012, {0, 0.055, 0}, {0.2, 0.4, 0.2}, 21, 0.5), 700), 30000);

  Simulation<Kokkos::Serial> reference(c, initial);
  reference.set_bar_moving(true);
  reference.advance(1000);
  const Flat expected = flatten(reference.host_state());

  on_backend([&](auto space) {
    using Space = decltype(space);
    Simulation<Space> sim(c, initial);
    sim.set_bar_moving(true);
    sim.advance(1000);
    EXPECT_TRUE(flatten(sim.host_state()) == expected);
    EXPECT_GT(sim.export_history().owner.size(), 25u);  // contacts with history
  });
}
