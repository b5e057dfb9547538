// The device-side stability guard: an under-resolved impact (excess overlap), a particle
// leaving the domain, and a NaN each end the advance with an EngineError naming the particle.
#include "backend.hpp"
#include "helpers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace granmix;
using namespace granmix::test;

namespace {
EngineConfig open_space() {
  EngineConfig c = paper_config();
  c.gravity = {0, 0, 0};
  c.grid_lo = {-0.1, -0.1, -0.1};
  c.grid_hi = {0.1, 0.1, 0.1};
  c.guard_margin = 0.01;
  return c;
}
}  // namespace

TEST(Guard, UnderResolvedImpactTripsOverlap) {
  on_backend([](auto space) {
    using Space = decltype(space);
    EngineConfig c = open_space();
    c.dt = 2e-4;  // about t_c / 1.5 at 10 m/s: the spheres pass deep into each other
    // A limit below the default 2: at the default the spheres pass through each other within
    // three steps and it is the domain check that trips (seen); this test is about the overlap.
    c.guard_overlap = 0.5;
    Simulation<Space> sim(
        c, make_store({{{-0.0105, 0, 0}, {10, 0, 0}, {0, 0, 0}, 0.01}, {{0.0105, 0, 0}, {-10, 0, 0}, {0, 0, 0}, 0.01}},
                      700));
    try {
      sim.advance(50);
      FAIL() << "the guard did not trip";
    } catch (const EngineError& e) {
      EXPECT_TRUE(e.flags & kErrorOverlap) << e.what();
      EXPECT_GT(e.worst_overlap, c.guard_overlap);
      EXPECT_TRUE(e.overlap_id == 0 || e.overlap_id == 1);
      EXPECT_NEAR(e.suggested_dt, 1e-4, 1e-18);
      EXPECT_NE(std::string(e.what()).find("suggested dt"), std::string::npos);
    }
  });
}

TEST(Guard, WellResolvedImpactDoesNotTrip) {
  on_backend([](auto space) {
    using Space = decltype(space);
    EngineConfig c = open_space();
    c.dt = 1e-6;
    Simulation<Space> sim(
        c, make_store({{{-0.0105, 0, 0}, {1, 0, 0}, {0, 0, 0}, 0.01}, {{0.0105, 0, 0}, {-1, 0, 0}, {0, 0, 0}, 0.01}},
                      700));
    EXPECT_NO_THROW(sim.advance(3000));
  });
}

TEST(Guard, ParticleLeavingTheDomainTrips) {
  on_backend([](auto space) {
    using Space = decltype(space);
    EngineConfig c = open_space();
    Simulation<Space> sim(
        c, make_store({{{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, 0.01}, {{0.05, 0.05, 0}, {0, 50, 0}, {0, 0, 0}, 0.01}}, 700));
    try {
      sim.advance(200);  // 50 m/s for 2 ms: 0.1 m, beyond grid (0.1) + margin (0.01)
      FAIL() << "the guard did not trip";
    } catch (const EngineError& e) {
      EXPECT_TRUE(e.flags & kErrorOutside) << e.what();
      EXPECT_EQ(e.outside_id, 1);
    }
  });
}

TEST(Guard, NonFiniteStateTrips) {
  on_backend([](auto space) {
    using Space = decltype(space);
    EngineConfig c = open_space();
    Simulation<Space> sim(c, make_store({{{0, 0, 0}, {std::numeric_limits<real>::quiet_NaN(), 0, 0}, {0, 0, 0}, 0.01},
                                         {{0.05, 0, 0}, {0, 0, 0}, {0, 0, 0}, 0.01}},
                                        700));
    try {
      sim.advance(1);
      FAIL() << "the guard did not trip";
    } catch (const EngineError& e) {
      EXPECT_TRUE(e.flags & kErrorNonFinite) << e.what();
      EXPECT_EQ(e.nonfinite_id, 0);
    }
  });
}

TEST(Guard, ParticleAboveTheSpeedLimitTrips) {
  on_backend([](auto space) {
    using Space = decltype(space);
    EngineConfig c = open_space();
    c.guard_speed = 20;
    // Particle 1 at 25 m/s, particle 0 at 15 m/s: only 1 is over the limit.
    Simulation<Space> sim(
        c, make_store({{{-0.05, 0, 0}, {15, 0, 0}, {0, 0, 0}, 0.01}, {{0.05, 0.05, 0}, {0, 0, 25}, {0, 0, 0}, 0.01}},
                      700));
    try {
      sim.advance(2);
      FAIL() << "the guard did not trip";
    } catch (const EngineError& e) {
      EXPECT_EQ(e.flags, kErrorSpeed) << e.what();
      EXPECT_EQ(e.speed_id, 1);
      EXPECT_NEAR(e.speed, 25, 1e-9);
      EXPECT_EQ(e.step, 2);
      EXPECT_NE(std::string(e.what()).find("moves at 25 m/s (limit 20 m/s)"), std::string::npos) << e.what();
    }
  });
}

TEST(Guard, SpeedBelowTheLimitOrLimitOffDoesNotTrip) {
  on_backend([](auto space) {
    using Space = decltype(space);
    EngineConfig c = open_space();
    const auto bed = make_store(
        {{{-0.05, 0, 0}, {15, 0, 0}, {0, 0, 0}, 0.01}, {{0.05, 0.05, 0}, {0, 0, 19.9}, {0, 0, 0}, 0.01}}, 700);
    c.guard_speed = 20;
    Simulation<Space> limited(c, bed);
    EXPECT_NO_THROW(limited.advance(10));
    c.guard_speed = 0;  // off
    Simulation<Space> off(c, make_store({{{0, 0, 0}, {0, 0, 1000}, {0, 0, 0}, 0.01}}, 700));
    EXPECT_NO_THROW(off.advance(2));
  });
}
