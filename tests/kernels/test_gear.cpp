// The time integrators, Gear-6 and velocity Verlet: measured convergence order on a harmonic
// oscillator and on a viscous spin-down, energy of an undamped frictionless bed.
#include "backend.hpp"
#include "helpers.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace granmix;
using namespace granmix::test;

namespace {

// A sphere resting on the floor under gravity: while it stays in contact, the Hooke law
// makes its height an undamped harmonic oscillator, y = y_eq + A cos(omega t).
template <class Space>
real oscillator_error(GearVariant variant, int steps_per_period, real* omega_out = nullptr,
                      TimeScheme scheme = TimeScheme::gear6) {
  const real r = 0.01, density = 700;
  EngineConfig c = paper_config();
  c.gear = variant;
  c.scheme = scheme;
  c.wall.gamma_n = c.wall.gamma_t = 0;
  c.planes.active[2] = true;
  c.grid_lo = {-0.1, -0.1, -0.1};
  c.grid_hi = {0.1, 0.1, 0.1};
  const real m = density * 4.0 / 3.0 * kPi * r * r * r;
  // Strong gravity gives a large amplitude, keeping round-off (ulp of y ~ r) far below the errors measured.
  const real k = c.wall.kn * r, g = 1e4;
  c.gravity = {0, -g, 0};
  const real omega = std::sqrt(k / m), period = 2 * kPi / omega;
  const real y_eq = r - m * g / k, amp = 0.5 * m * g / k;
  c.dt = period / steps_per_period;
  // Exact initial derivatives (y''' = y^(5) = 0 at the turning point, y'''' = A omega^4): the
  // start-up values would otherwise add an error of their own and hide the method's order.
  // (Verlet needs only the acceleration, which the fresh start computes from the force.)
  HostParticles s = make_store({{{0, y_eq + amp, 0}, {0, 0, 0}, {0, 0, 0}, r}}, density);
  if (scheme == TimeScheme::gear6) s.d4x(0, 1) = amp * omega * omega * omega * omega;
  Simulation<Space> sim(c, s);
  const int periods = 3;
  sim.advance(static_cast<std::int64_t>(periods) * steps_per_period);
  const real t = sim.time();
  const HostParticles end = sim.host_state();
  if (omega_out) *omega_out = omega;
  // Phase-space error: position and velocity (the corrector's velocity coefficient shows up
  // only in the latter).
  return std::abs(end.x(0, 1) - (y_eq + amp * std::cos(omega * t))) / amp +
         std::abs(end.v(0, 1) + amp * omega * std::sin(omega * t)) / (amp * omega);
}
}  // namespace

TEST(Gear, ConvergenceOrderOnHarmonicOscillator) {
  // Gear's 6-value predictor-corrector for y'' = f(y) has local truncation error O(dt^6) and
  // global error O(dt^5) on smooth problems (Gear 1971, ch. 9; Allen & Tildesley 1987,
  // sec. 3.2 and app. E): the measured order of the phase-space error must be 5, for c0 =
  // 3/16 and for the 3/20 variant alike (with 3/20 the position error constant is very
  // small on this problem and the velocity error sets the order, measured 5.5 here, still
  // falling toward 5). A wrong corrector coefficient (c1 or c3 off by a few percent) drops
  // it to about 4.1-4.3.
  on_backend([](auto space) {
    using Space = decltype(space);
    for (const GearVariant v : {GearVariant::position_forces, GearVariant::velocity_forces}) {
      const real e1 = oscillator_error<Space>(v, 100), e2 = oscillator_error<Space>(v, 200),
                 e3 = oscillator_error<Space>(v, 400);
      const real p1 = std::log2(e1 / e2), p2 = std::log2(e2 / e3);
      std::printf("Gear %s: errors %.3e %.3e %.3e, orders %.2f %.2f\n",
                  v == GearVariant::position_forces ? "c0=3/16" : "c0=3/20", e1, e2, e3, p1, p2);
      // The order, loosely (5.1 and 5.5 measured, both still drifting toward 5), and the error
      // itself at the finest step, within twice what the coefficients give (2.0e-10 for
      // 3/16, 2.9e-11 for 3/20): a coefficient off by a few percent raises it tenfold or more.
      EXPECT_GT(p2, 4.7);
      EXPECT_LT(p2, 6.0);
      EXPECT_LT(e3, v == GearVariant::position_forces ? 4e-10 : 6e-11);
    }
  });
}

namespace {
//! The largest |E / E0 - 1| of 200 undamped frictionless particles in a closed box over 1e5
//! steps of the paper's dt (checked every 1000 steps).
template <class Space>
real undamped_bed_energy_error(TimeScheme scheme) {
  EngineConfig c = paper_config();
  c.scheme = scheme;
  for (ContactParams* p : {&c.particle, &c.wall}) {
    p->gamma_n = p->gamma_t = 0;
    p->mu = 0;
  }
  box_walls(c, {0, 0, 0}, {0.1, 0.3, 0.1}, false);
  Simulation<Space> sim(c, make_store(lattice_bed(200, 0.005, 0.01, {0, 0, 0}, {0.1, 0.3, 0.1}, 9, 0.5), 700));
  const real e0 = mechanical_energy(sim.host_state(), c);
  real worst = 0;
  for (int chunk = 0; chunk < 100; ++chunk) {
    sim.advance(1000);
    worst = std::max(worst, std::abs(mechanical_energy(sim.host_state(), c) / e0 - 1));
  }
  return worst;
}
}  // namespace

TEST(Gear, UndampedFrictionlessBedConservesEnergy) {
  // 200 particles falling and colliding in a closed box for 1e5 steps (1 s) at the paper's
  // dt = 1e-5, about t_c / 30 for the smallest pair. Bound: |E - E0| / E0 < 1e-3 at every
  // check (measured 1.8e-4 with c0 = 3/20, 2.6e-4 with 3/16; 2.3e-5 at dt = 5e-6). The
  // error comes from the collisions: the Hooke force has a kink at first touch, which costs a
  // predictor-corrector its high order (Danby, Shrimpton & Palmer 2013).
  on_backend([](auto space) {
    using Space = decltype(space);
    const real worst = undamped_bed_energy_error<Space>(TimeScheme::gear6);
    std::printf("Undamped bed: max |E/E0 - 1| over 1e5 steps = %.3e\n", worst);
    EXPECT_LT(worst, 1e-3);
  });
}

namespace {
// A spinning sphere resting on the floor, with a purely viscous tangential contact (k_t = 0,
// no Coulomb limit): the slip s = v_x + omega_z l (l = r - h/2, the lever) obeys
// s' = -lambda s with lambda = gamma_t m / M*, 1/M* = 1/m + l^2/I, so the translational
// (second-order) and rotational (first-order) Gear sets both integrate a smooth, exactly
// solvable, velocity-dependent problem.
template <class Space>
real spin_down_error(int steps_per_decay, TimeScheme scheme = TimeScheme::gear6) {
  const real r = 0.01, density = 700, g = 10;
  EngineConfig c = paper_config();
  c.scheme = scheme;
  c.wall.kt = 0;
  c.wall.gamma_n = 0;
  c.wall.mu = 1e9;
  c.gravity = {0, -g, 0};
  c.planes.active[2] = true;
  c.grid_lo = {-0.5, -0.1, -0.1};
  c.grid_hi = {0.5, 0.1, 0.1};
  HostParticles s = make_store({{{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, r}}, density);
  const real m = s.mass(0), inertia = s.inertia(0);
  const real h0 = m * g / (c.wall.kn * r);  // resting overlap: no normal motion
  const real l = r - 0.5 * h0;
  const real w0 = -30.0, s0 = w0 * l;
  const real m_star = 1.0 / (1.0 / m + l * l / inertia);
  const real lambda = c.wall.gamma_t * m / m_star;
  c.dt = 1.0 / (lambda * steps_per_decay);
  s.x(0, 1) = r - h0;
  s.w(0, 2) = w0;
  // Exact initial derivatives: v^(k) = -gamma_t (-lambda)^(k-1) s0, omega^(k) = -(l gamma_t m / I)(-lambda)^(k-1) s0.
  real pow_l = 1;
  for (int k = 1; k <= 5; ++k) {
    const real vk = -c.wall.gamma_t * pow_l * s0, wk = -(l * c.wall.gamma_t * m / inertia) * pow_l * s0;
    if (k >= 1 && k <= 4) (k == 1 ? s.d2x : k == 2 ? s.d3x : k == 3 ? s.d4x : s.d5x)(0, 0) = vk;
    (k == 1 ? s.d1w : k == 2 ? s.d2w : k == 3 ? s.d3w : k == 4 ? s.d4w : s.d5w)(0, 2) = wk;
    pow_l *= -lambda;
  }
  // Gear starts from the exact derivatives; Verlet from the acceleration of the force (a fresh start).
  Simulation<Space> sim(c, s, scheme == TimeScheme::gear6 ? StartMode::resume : StartMode::fresh);
  sim.advance(3 * steps_per_decay);
  const real t = sim.time(), decay = std::exp(-lambda * t);
  const real v_exact = (m_star / m) * (s0 * decay - s0);
  const real w_exact = w0 + (l * m_star / inertia) * (s0 * decay - s0);
  const HostParticles e = sim.host_state();
  return std::abs(e.v(0, 0) - v_exact) / std::abs(s0) + std::abs(e.w(0, 2) - w_exact) / std::abs(w0);
}
}  // namespace

TEST(Gear, RotationalConvergenceOrderOnViscousSpinDown) {
  // The same order, 5, for the coupled spin and slide of a velocity-dependent problem: this
  // pins the first-order (rotational) coefficient set as well.
  on_backend([](auto space) {
    using Space = decltype(space);
    const real e1 = spin_down_error<Space>(25), e2 = spin_down_error<Space>(50), e3 = spin_down_error<Space>(100);
    std::printf("Spin-down: errors %.3e %.3e %.3e, orders %.2f %.2f\n", e1, e2, e3, std::log2(e1 / e2),
                std::log2(e2 / e3));
    EXPECT_GT(std::log2(e2 / e3), 4.7);
    EXPECT_LT(std::log2(e2 / e3), 5.6);
  });
}

// Velocity Verlet (kernels/verlet_step.hpp). Its global error is second order where the force
// depends on position only; where it depends on velocity (damping, friction) the force of a
// step sees the half-step velocity, which makes that part first order (measured below).

TEST(Verlet, SecondOrderOnHarmonicOscillator) {
  on_backend([](auto space) {
    using Space = decltype(space);
    const GearVariant unused = GearVariant::velocity_forces;
    const real e1 = oscillator_error<Space>(unused, 100, nullptr, TimeScheme::verlet);
    const real e2 = oscillator_error<Space>(unused, 200, nullptr, TimeScheme::verlet);
    const real e3 = oscillator_error<Space>(unused, 400, nullptr, TimeScheme::verlet);
    const real p1 = std::log2(e1 / e2), p2 = std::log2(e2 / e3);
    std::printf("Verlet oscillator: errors %.3e %.3e %.3e, orders %.2f %.2f\n", e1, e2, e3, p1, p2);
    // Measured 2.00 and 1.94e-4 at 400 steps per period (deterministic: no FMA, the same on
    // every backend). A drift with the velocity before the half kick is second order too but
    // gives 3.2e-4: the bound on the error constant is what catches it.
    EXPECT_GT(p2, 1.9);
    EXPECT_LT(p2, 2.1);
    EXPECT_LT(e3, 2.5e-4);
  });
}

TEST(Verlet, FirstOrderOnViscousSpinDown) {
  on_backend([](auto space) {
    using Space = decltype(space);
    const real e1 = spin_down_error<Space>(25, TimeScheme::verlet), e2 = spin_down_error<Space>(50, TimeScheme::verlet),
               e3 = spin_down_error<Space>(100, TimeScheme::verlet);
    std::printf("Verlet spin-down: errors %.3e %.3e %.3e, orders %.2f %.2f\n", e1, e2, e3, std::log2(e1 / e2),
                std::log2(e2 / e3));
    // Measured 1.00 and 7.4e-4 at 100 steps per decay time: the viscous force of a step is
    // that of the half-step velocity, an O(dt) error per step in the acceleration.
    EXPECT_GT(std::log2(e2 / e3), 0.9);
    EXPECT_LT(std::log2(e2 / e3), 1.2);
    EXPECT_LT(e3, 1.5e-3);
  });
}

TEST(Verlet, UndampedFrictionlessBedEnergyStaysBounded) {
  on_backend([](auto space) {
    using Space = decltype(space);
    const real worst = undamped_bed_energy_error<Space>(TimeScheme::verlet);
    std::printf("Verlet undamped bed: max |E/E0 - 1| over 1e5 steps = %.3e\n", worst);
    EXPECT_LT(worst, 1e-3);  // measured 2.6e-4 (Gear-6: 1.2e-4), the bound of the Gear test
  });
}
