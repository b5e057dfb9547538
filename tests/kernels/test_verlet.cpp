// Velocity Verlet keeps the engine's determinism and restart guarantees: the state after N
// steps is bitwise the same on every backend and thread count, advancing in pieces equals
// advancing at once, and a run rebuilt from the host state and pair history continues bit for
// bit. Its accuracy is measured in test_gear.cpp (orders) and test_impacts.cpp (restitution).
#include "backend.hpp"
#include "helpers.hpp"

#include <gtest/gtest.h>

using namespace granmix;
using namespace granmix::test;

namespace {
EngineConfig verlet_box() {
  EngineConfig c = small_stirred_box();
  c.scheme = TimeScheme::verlet;
  return c;
}
}  // namespace

TEST(Verlet, BitwiseEqualToSerialAndInPieces) {
  const EngineConfig c = verlet_box();
  const HostParticles bed = small_stirred_bed(c, 8, 25000);
  Simulation<Kokkos::Serial> reference(c, bed);
  reference.set_bar_moving(true);
  reference.advance(1500);
  const Flat expected = flatten(reference.host_state());
  on_backend([&](auto space) {
    using Space = decltype(space);
    Simulation<Space> whole(c, bed), pieces(c, bed);
    whole.set_bar_moving(true);
    pieces.set_bar_moving(true);
    whole.advance(1500);
    for (int n : {1, 299, 700, 500}) pieces.advance(n);
    EXPECT_TRUE(flatten(whole.host_state()) == expected);
    EXPECT_TRUE(flatten(pieces.host_state()) == expected);
    EXPECT_GT(whole.export_history().owner.size(), 25u);  // contacts with history
  });
}

TEST(Verlet, ResumeFromStateAndHistoryIsBitwiseEqual) {
  on_backend([](auto space) {
    using Space = decltype(space);
    const EngineConfig c = verlet_box();
    const HostParticles bed = small_stirred_bed(c, 8, 25000);
    Simulation<Space> reference(c, bed);
    reference.set_bar_moving(true);
    reference.advance(800);
    // The checkpoint's content: x, v, w and the two accelerations (d2x, d1w) with the pair history.
    const HostParticles saved = reference.host_state();
    const PairHistory history = reference.export_history();
    Simulation<Space> resumed(c, saved, StartMode::resume);
    resumed.import_history(history);
    resumed.reset_clock(reference.step_count());
    resumed.set_bar_moving(true);
    reference.advance(1200);
    resumed.advance(1200);
    EXPECT_TRUE(flatten(reference.host_state()) == flatten(resumed.host_state()));

    // A fresh start recomputes the accelerations (with the history not advanced): the runs part.
    Simulation<Space> restarted(c, saved, StartMode::fresh);
    restarted.import_history(history);
    restarted.reset_clock(800);
    restarted.set_bar_moving(true);
    restarted.advance(1200);
    EXPECT_FALSE(flatten(reference.host_state()) == flatten(restarted.host_state()));
  });
}

TEST(Verlet, DiffersFromGear) {
  // The scheme choice reaches the step loop: the same bed and steps under Gear-6 end elsewhere.
  const EngineConfig verlet = verlet_box();
  EngineConfig gear = verlet;
  gear.scheme = TimeScheme::gear6;
  const HostParticles bed = small_stirred_bed(gear, 8, 25000);
  Simulation<Kokkos::Serial> a(verlet, bed), b(gear, bed);
  a.advance(200);
  b.advance(200);
  EXPECT_FALSE(flatten(a.host_state()) == flatten(b.host_state()));
}
