// The wall and bar candidates (wall_list.hpp, build_wall_list.hpp): a list built at a neighbor
// build must hold every wall and bar contact until the next build, including the bar's, which
// moves while the particles rest. Checked against a list rebuilt every step (bitwise the same
// trajectory) and with a bar that sweeps onto a particle at rest.
#include "backend.hpp"
#include "helpers.hpp"

#include <gtest/gtest.h>

using namespace granmix;
using namespace granmix::test;

namespace {
//! No gravity, no planes: one particle at rest in front of the bar, which moves toward it.
EngineConfig bar_only() {
  EngineConfig c = paper_config();
  c.gravity = {0, 0, 0};
  c.grid_lo = {0, 0, 0};
  c.grid_hi = {0.2, 0.1, 0.1};
  c.has_bar = true;
  c.bar.size = {0.02, 0.04, 0.1};
  c.bar.origin = {0.02, 0.0, 0.0};
  c.bar.stroke = 0.1;
  c.bar.period = 2.0;  // 0.1 m/s
  c.skin = 0.001;
  return c;
}
}  // namespace

TEST(WallList, TheMovingBarReachesAParticleAtRest) {
  on_backend([](auto space) {
    using Space = decltype(space);
    EngineConfig c = bar_only();
    // The particle's surface 10 skins from the bar's +x face: no candidate at the first build,
    // and it never moves by itself, so only the bar's own displacement can trigger a rebuild.
    const real r = 0.005, gap = 0.01;
    const HostParticles one = make_store({Ball{{0.04 + gap + r, 0.02, 0.05}, {0, 0, 0}, {0, 0, 0}, r}}, 700);
    Simulation<Space> lazy(c, one);
    c.rebuild_every_step = true;
    Simulation<Space> eager(c, one);
    for (auto* sim : {&lazy, &eager}) {
      sim->reset_clock(0);
      sim->set_bar_moving(true);
    }
    // The bar covers the gap in 0.1 s (10000 steps) and pushes for 0.02 s more.
    lazy.advance(12000);
    eager.advance(12000);
    const HostParticles after = lazy.host_state();
    EXPECT_GT(after.v(0, 0), 0.05) << "the bar pushed the particle along +x";
    EXPECT_GT(after.x(0, 0), 0.04 + gap + r) << "the particle moved ahead of the bar";
    EXPECT_GT(lazy.rebuild_count(), 10) << "the bar's displacement rebuilt the list";
    EXPECT_LT(lazy.rebuild_count(), 12000 / 4);
    EXPECT_TRUE(flatten(after) == flatten(eager.host_state())) << "the same trajectory as a list rebuilt every step";
  });
}

TEST(WallList, StirredBedIndependentOfRebuildSchedule) {
  on_backend([](auto space) {
    using Space = decltype(space);
    EngineConfig c = small_stirred_box();  // the bar moves half the skin in 100 steps
    c.skin = 0.001;
    const HostParticles bed = small_stirred_bed(c, 5, 15000);
    Simulation<Space> lazy(c, bed);
    c.rebuild_every_step = true;
    Simulation<Space> eager(c, bed);
    for (auto* sim : {&lazy, &eager}) sim->set_bar_moving(true);
    lazy.advance(3000);
    eager.advance(3000);
    EXPECT_LT(lazy.rebuild_count(), 3000 / 4);
    EXPECT_TRUE(flatten(lazy.host_state()) == flatten(eager.host_state()));
    const HostParticles s = lazy.host_state();
    int bar_history = 0;
    for (int i = 0; i < s.size(); ++i)
      bar_history += s.wall_history(i, kBarSlot, 0) != 0 || s.wall_history(i, kBarSlot, 1) != 0 ||
                     s.wall_history(i, kBarSlot, 2) != 0;
    EXPECT_GT(bar_history, 3) << "particles in contact with the bar at the end: the comparison covers its contacts";
  });
}
