// The force-limited bar drive (bar_drive.hpp, Simulation with EngineConfig::bar_max_force):
// the drive's rule on its own (a given force, a known schedule), then in the engine: a bar
// squeezing one particle against a wall (the force read back against the Hooke force of the
// particle's own overlap, each step's stall against the force before it), a restart through
// stalls, and Serial against the backend under test with the limit active.
#include "backend.hpp"
#include "helpers.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace granmix;
using namespace granmix::test;

namespace {
BarMotion motion() {
  BarMotion m;
  m.size = {0.04, 0.05, 0.2};
  m.origin = {0.03, 0, 0};
  m.stroke = 0.1;
  m.period = 0.02;  // 10 m/s: 1000 steps of 1e-5 s per period
  return m;
}
constexpr real kDt = 1e-5;
}  // namespace

TEST(BarDrive, WithoutResistanceItIsTheRigidScheduleBitForBit) {
  const BarMotion m = motion();
  BarDrive d;
  for (int k = 1; k <= 2500; ++k) {
    const real t = k * kDt;
    d.force_x = 0.3 * std::sin(0.01 * k);  // below the limit either way
    d.step(m, t, true, 1.0);
    const BarState rigid = m.at(t, true);
    ASSERT_EQ(d.bar(m).lo.x, rigid.lo.x) << "step " << k;
    ASSERT_EQ(d.velocity, rigid.velocity.x) << "step " << k;
  }
  EXPECT_EQ(d.stalled_steps, 0);
  EXPECT_EQ(d.shift, 0.0);
}

TEST(BarDrive, StandsOnlyWhenPushedBackAlongItsMotionBeyondTheLimit) {
  const BarMotion m = motion();
  const real limit = 2.0;
  // t in the forward half (speed +10 m/s): pushed back means a force along -x.
  struct Case {
    real force_x;
    bool stands;
  } forward[] = {{-2.0000001, true}, {-2.0, false}, {-1.0, false}, {0.0, false}, {5.0, false}, {-50, true}};
  for (const Case& c : forward) {
    BarDrive d;
    d.step(m, 0.001, true, limit);  // to offset 0.01
    const real before = d.offset;
    d.force_x = c.force_x;
    d.step(m, 0.001 + kDt, true, limit);
    EXPECT_EQ(d.offset == before, c.stands) << "force " << c.force_x;
    EXPECT_EQ(d.stalled_steps, c.stands ? 1 : 0) << "force " << c.force_x;
    EXPECT_EQ(d.velocity, c.stands ? 0.0 : 10.0) << "force " << c.force_x;
  }
  // The backward half (speed -10 m/s): pushed back means a force along +x.
  for (const Case& c : forward) {
    BarDrive d;
    d.step(m, 0.015, true, limit);
    const real before = d.offset;
    d.force_x = -c.force_x;
    d.step(m, 0.015 + kDt, true, limit);
    EXPECT_EQ(d.offset == before, c.stands) << "force " << -c.force_x;
    EXPECT_EQ(d.velocity, c.stands ? 0.0 : -10.0);
  }
  // A bar at rest (the bed settling) neither moves nor counts stalls.
  BarDrive rest;
  rest.force_x = -100;
  rest.step(m, 0.001, false, limit);
  EXPECT_EQ(rest.offset, 0.0);
  EXPECT_EQ(rest.stalled_steps, 0);
}

TEST(BarDrive, GoesOnFromWhereItStoodTurnsWithTheScheduleAndWaitsAtTheStart) {
  const BarMotion m = motion();
  const real u = 10.0, limit = 1.0;
  BarDrive d;
  real lowest = 0, highest = 0;
  int k = 1;
  auto step = [&](real force) {
    d.force_x = force;
    d.step(m, k * kDt, true, limit);
    lowest = std::min(lowest, d.offset);
    highest = std::max(highest, d.offset);
    ++k;
  };
  for (; k <= 200;) step(0);               // free: offset 0.02 at step 200
  for (int s = 0; s < 300; ++s) step(-5);  // stands 300 steps (3 mm of schedule)
  EXPECT_EQ(d.stalled_steps, 300);
  EXPECT_NEAR(d.offset, 200 * u * kDt, 1e-15);
  step(0);  // goes on at the scheduled speed from where it stood
  EXPECT_NEAR(d.offset, 201 * u * kDt, 1e-12);
  EXPECT_EQ(d.velocity, u);
  for (; k <= 999;) step(0);  // the schedule turns at t = 10 ms (step 1000), offset 0.1 on schedule
  const real at_turn = d.offset;
  EXPECT_NEAR(at_turn, (999 - 300) * u * kDt, 1e-12) << "3 cm short of the schedule's extreme";
  step(0);
  step(0);
  EXPECT_EQ(d.velocity, -u) << "turned with the schedule";
  EXPECT_LT(d.offset, at_turn);
  EXPECT_GT(d.offset, at_turn - 3 * u * kDt);
  // Back at the start 300 steps early: it waits there until the schedule turns again.
  for (; k <= 1999;) step(0);
  EXPECT_EQ(d.offset, 0.0);
  EXPECT_EQ(d.velocity, 0.0);
  for (; k <= 2002;) step(0);
  EXPECT_EQ(d.velocity, u);
  EXPECT_GT(d.offset, 0.0);
  EXPECT_LT(d.offset, 3 * u * kDt);
  EXPECT_GE(lowest, 0.0);
  EXPECT_LE(highest, m.stroke);
}

namespace {
//! No gravity, no friction work, no damping: one particle touching the x+ wall, 2 mm in front
//! of the bar, which moves toward it at 0.1 m/s and squeezes it against the wall.
EngineConfig squeeze(std::optional<real> limit) {
  EngineConfig c = paper_config();
  c.gravity = {0, 0, 0};
  c.particle.gamma_n = c.particle.gamma_t = 0;
  c.wall = c.particle;
  c.grid_lo = {0, 0, 0};
  c.grid_hi = {0.1, 0.1, 0.1};
  c.planes.active[1] = true;  // x+
  c.planes.position[1] = 0.052;
  c.has_bar = true;
  c.bar.size = {0.02, 0.04, 0.1};
  c.bar.origin = {0.02, 0.0, 0.0};
  c.bar.stroke = 0.03;
  c.bar.period = 0.6;  // 0.1 m/s
  c.bar_max_force = limit;
  return c;
}
constexpr real kR = 0.005;
HostParticles squeezed_particle() {
  return make_store({Ball{{0.052 - kR, 0.02, 0.05}, {0, 0, 0}, {0, 0, 0}, kR}}, 700);
}
}  // namespace

TEST(BarDrive, SqueezingAParticleAgainstAWallItStandsAtTheLimitAndOnlyThere) {
  on_backend([](auto space) {
    using Space = decltype(space);
    const real limit = 5.0;  // N: an overlap of 5 / (k_n r) = 0.12 mm at each contact
    const EngineConfig c = squeeze(limit);
    Simulation<Space> sim(c, squeezed_particle());
    sim.set_bar_moving(true);
    int stands = 0, moves_while_pushed = 0;
    real largest_push = 0;
    for (int k = 0; k < 5000; ++k) {
      const BarDrive before = sim.bar_drive();
      sim.advance(1);
      const BarDrive& after = sim.bar_drive();
      const bool stood = after.stalled_steps == before.stalled_steps + 1;
      ASSERT_EQ(stood, -before.force_x > limit) << "step " << k << ": force before " << before.force_x;
      ASSERT_EQ(stood, after.offset == before.offset) << "step " << k;
      stands += stood;
      moves_while_pushed += !stood && -before.force_x > 0;
      largest_push = std::max(largest_push, -after.force_x);
      // The force read back is the Hooke force of the bar's overlap with the particle (no
      // damping, a purely normal contact), from the state: the force was evaluated at the
      // predictor's positions, which differ from the corrected ones by up to 1e-9 m at the
      // first touch (0.1 % of one step's force increment, k_n r u dt = 0.04 N).
      const HostParticles h = sim.host_state();
      const real bar_face = c.bar.origin.x + c.bar.size.x + after.offset;
      const real overlap = kR - (h.x(0, 0) - bar_face);
      const real hooke = overlap > 0 ? c.wall.kn * kR * overlap : 0.0;
      ASSERT_NEAR(-after.force_x, hooke, 1e-4 * limit + 1e-3 * hooke) << "step " << k;
    }
    EXPECT_GT(stands, 100) << "the bar stood still for a good part of the squeeze";
    EXPECT_GT(moves_while_pushed, 100) << "and pushed below the limit before";
    // It stands at the limit: the push exceeds it by at most what one step of travel adds
    // while the particle rings between the bar and the wall (undamped).
    EXPECT_GT(largest_push, limit);
    EXPECT_LT(largest_push, 1.5 * limit);
    EXPECT_NEAR(sim.bar_force_x(), sim.bar_drive().force_x, 0.0);

    // The rigid drive crushes the particle: an overlap many times larger.
    Simulation<Space> rigid(squeeze(std::nullopt), squeezed_particle());
    rigid.set_bar_moving(true);
    rigid.advance(5000);
    EXPECT_GT(rigid.max_overlap_ratio(), 5 * sim.max_overlap_ratio());
    EXPECT_EQ(rigid.bar_drive().stalled_steps, 0);
    EXPECT_LT(rigid.bar_force_x(), -5 * limit);
  });
}

namespace {
EngineConfig stirred_limited() {
  EngineConfig c = small_stirred_box();
  c.bar_max_force = 0.3;
  return c;
}
}  // namespace

TEST(BarDrive, ResumedThroughStallsBitwiseEqual) {
  on_backend([](auto space) {
    using Space = decltype(space);
    const EngineConfig c = stirred_limited();
    const HostParticles bed = small_stirred_bed(c, 8, 25000);
    Simulation<Space> reference(c, bed);
    reference.set_bar_moving(true);
    reference.advance(1500);
    ASSERT_GT(reference.bar_drive().stalled_steps, 0) << "the limit acts before the checkpoint";

    const HostParticles saved = reference.host_state();
    const PairHistory history = reference.export_history();
    const BarDrive drive = reference.bar_drive();
    Simulation<Space> resumed(c, saved, StartMode::resume);
    resumed.import_history(history);
    resumed.reset_clock(reference.step_count());
    resumed.set_bar_moving(true);
    resumed.set_bar_drive(drive);

    reference.advance(1500);
    resumed.advance(1500);
    EXPECT_GT(reference.bar_drive().stalled_steps, drive.stalled_steps) << "and after it";
    EXPECT_LT(reference.bar_drive().stalled_steps - drive.stalled_steps, 1500) << "the bar also moved";
    EXPECT_TRUE(reference.bar_drive() == resumed.bar_drive());
    EXPECT_TRUE(flatten(reference.host_state()) == flatten(resumed.host_state()));

    // Without the drive's state the resumed bar jumps to its schedule, 7 mm into the bed: the
    // runs part (or the crushed bed trips the guard).
    Simulation<Space> forgetful(c, saved, StartMode::resume);
    forgetful.import_history(history);
    forgetful.reset_clock(1500);
    forgetful.set_bar_moving(true);
    bool parted = true;
    try {
      forgetful.advance(1500);
      parted = !(flatten(reference.host_state()) == flatten(forgetful.host_state()));
    } catch (const EngineError&) {
    }
    EXPECT_TRUE(parted);
  });
}

TEST(BarDrive, LimitedDriveBitwiseEqualToSerial) {
  const EngineConfig c = stirred_limited();
  const HostParticles bed = small_stirred_bed(c, 9, 25000);
  Simulation<Kokkos::Serial> reference(c, bed);
  reference.set_bar_moving(true);
  reference.advance(2000);
  ASSERT_GT(reference.bar_drive().stalled_steps, 0);
  on_backend([&](auto space) {
    using Space = decltype(space);
    Simulation<Space> sim(c, bed);
    sim.set_bar_moving(true);
    sim.advance(2000);
    EXPECT_TRUE(sim.bar_drive() == reference.bar_drive());
    EXPECT_TRUE(flatten(sim.host_state()) == flatten(reference.host_state()));
  });
}
