// make_engine_config and dt = "auto": mapping of every field, contact times against hand
// computations and against a direct numerical integration of one collision.
#include "scene/contact_time.hpp"
#include "scene/engine_config.hpp"
#include "scene_test_util.hpp"

#include <cmath>

namespace granmix::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

BedExtent paper_extent() {
  BedExtent e;
  e.rmin = 0.005;
  e.rmax = 0.015;
  e.height = 0.8;
  return e;
}

TEST(EngineConfig, PaperMapping) {
  const Scene s = default_scene();
  const EngineConfig c = make_engine_config(s, paper_extent());
  // Planes: slot 2 axis + side, at the domain's faces; all but y+.
  const double pos[6] = {0, 0.2, 0, 0.4, 0, 0.2};
  const bool active[6] = {true, true, true, false, true, true};
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(c.planes.position[k], pos[k]) << k;
    EXPECT_EQ(c.planes.active[k], active[k]) << k;
  }
  EXPECT_TRUE(c.has_bar);
  EXPECT_EQ(c.bar.size.x, 0.04);
  EXPECT_EQ(c.bar.size.y, 0.05);
  EXPECT_EQ(c.bar.size.z, 0.2);
  EXPECT_EQ(c.bar.origin.x, 0.03);
  EXPECT_EQ(c.bar.origin.y, 0.0);
  EXPECT_EQ(c.bar.origin.z, 0.0);
  EXPECT_EQ(c.bar.stroke, 0.1);
  EXPECT_EQ(c.bar.period, 20.0);
  // k_n = (4/3) E / (2 (1 - nu)), k_t = (8/3) G / (2 - nu) with E = 1e7, nu = 0.2, G = 3e6.
  EXPECT_NEAR(c.particle.kn, 8333333.333333333, 1e-6);
  EXPECT_NEAR(c.particle.kt, 4444444.444444444, 1e-6);
  EXPECT_EQ(c.particle.gamma_n, 100.0);
  EXPECT_EQ(c.particle.gamma_t, 100.0);
  EXPECT_EQ(c.particle.mu, 0.5);
  EXPECT_EQ(c.wall.kn, c.particle.kn);
  EXPECT_EQ(c.wall.kt, c.particle.kt);
  EXPECT_EQ(c.wall.mu, 0.5);
  EXPECT_EQ(c.law, NormalLaw::hooke);
  EXPECT_EQ(c.dt, 1e-5);
  EXPECT_EQ(c.gravity.y, -10.0);
  EXPECT_EQ(c.skin, 0.001);
  // Grid: the box, stretched up to the bed's reach.
  EXPECT_EQ(c.grid_lo.x, 0.0);
  EXPECT_EQ(c.grid_lo.y, 0.0);
  EXPECT_EQ(c.grid_hi.x, 0.2);
  EXPECT_EQ(c.grid_hi.y, 0.8);
  EXPECT_EQ(c.grid_hi.z, 0.2);
}

TEST(EngineConfig, WallMaterialLawBarAndGrid) {
  const Scene s =
      default_scene({"wall_material.friction=0.9", "wall_material.youngs_modulus=2e7", "wall_material.poisson_ratio=0",
                     "wall_material.shear_modulus=1e6", "wall_material.damping_normal=5", "contact.normal=hertz",
                     "domain.min=[-0.1,0,-0.1]", "stirrer.start=[0.0,0.01]"});
  const EngineConfig c = make_engine_config(s, paper_extent());
  EXPECT_EQ(c.law, NormalLaw::hertz);
  EXPECT_EQ(c.particle.mu, 0.5);
  EXPECT_EQ(c.wall.mu, 0.9);
  EXPECT_NEAR(c.wall.kn, (4.0 / 3.0) * 2e7 / 2.0, 1e-6);
  EXPECT_NEAR(c.wall.kt, (8.0 / 3.0) * 1e6 / 2.0, 1e-6);
  EXPECT_EQ(c.wall.gamma_n, 5.0);
  EXPECT_EQ(c.wall.gamma_t, 100.0);
  EXPECT_EQ(c.planes.position[0], -0.1);
  EXPECT_EQ(c.planes.position[4], -0.1);
  EXPECT_DOUBLE_EQ(c.bar.size.z, 0.3);
  EXPECT_EQ(c.bar.origin.z, -0.1);
  EXPECT_EQ(c.bar.origin.y, 0.01);
  EXPECT_EQ(c.grid_lo.z, -0.1);
  // The bar's left face at t = T/2 is start + stroke (walls.hpp's triangle wave).
  EXPECT_NEAR(c.bar.at(10.0, true).lo.x, 0.1, 1e-15);
  const EngineConfig no_bar = make_engine_config(parse_scene(kMinimalScene), paper_extent());
  EXPECT_FALSE(no_bar.has_bar);
  // Bed reaching below the box when gravity points up (+y).
  const Scene flipped = default_scene({"physics.gravity=[0,10,0]"});
  const EngineConfig f = make_engine_config(flipped, paper_extent());
  EXPECT_DOUBLE_EQ(f.grid_lo.y, 0.4 - 0.8);
  EXPECT_EQ(f.grid_hi.y, 0.4);
}

TEST(EngineConfig, TangentialStartReachesParticlesAndWalls) {
  const EngineConfig step = make_engine_config(default_scene(), paper_extent());
  EXPECT_FALSE(step.particle.tangential_from_touch);
  EXPECT_FALSE(step.wall.tangential_from_touch);
  const EngineConfig touch = make_engine_config(default_scene({"contact.tangential_start=touch"}), paper_extent());
  EXPECT_TRUE(touch.particle.tangential_from_touch);
  EXPECT_TRUE(touch.wall.tangential_from_touch);
}

TEST(EngineConfig, EmptyBedIsRejected) {
  EXPECT_THROW(make_engine_config(default_scene(), BedExtent{}), std::invalid_argument);
}

TEST(ContactTime, HookeAgainstHandComputation) {
  const double kn = (4.0 / 3.0) * 1e7 / (2.0 * 0.8);
  const double m = 700 * (4.0 / 3.0) * kPi * 0.005 * 0.005 * 0.005;
  const double w0 = std::sqrt(kn * 0.0025 / (0.5 * m));
  const double expected = kPi / std::sqrt(w0 * w0 - 50.0 * 50.0);
  EXPECT_NEAR(contact_time::sphere_mass(700, 0.005), m, 1e-18);
  EXPECT_NEAR(contact_time::hooke(kn, 0.0025, 0.5 * m, 100.0), expected, 1e-15);
  EXPECT_NEAR(expected, 2.9464e-4, 1e-7);  // the paper's smallest pair: dt = 1e-5 is t_c / 29
  // Over-damped: falls back to the undamped half period.
  EXPECT_NEAR(contact_time::hooke(1.0, 1.0, 1.0, 10.0), kPi, 1e-15);
}

//! Duration of one contact, integrating m h'' = -F(h) - m gamma h' from h = 0, h' = v with
//! small RK4 steps until h < 0 again (independent of the closed forms under test).
template <class Force>
double integrate_contact(Force force, double m, double gamma, double v) {
  double h = 0, u = v, t = 0;
  const double dt = 1e-9;
  auto acc = [&](double hh, double uu) { return -force(hh > 0 ? hh : 0) / m - gamma * uu; };
  for (;;) {
    const double k1h = u, k1u = acc(h, u);
    const double k2h = u + 0.5 * dt * k1u, k2u = acc(h + 0.5 * dt * k1h, u + 0.5 * dt * k1u);
    const double k3h = u + 0.5 * dt * k2u, k3u = acc(h + 0.5 * dt * k2h, u + 0.5 * dt * k2u);
    const double k4h = u + dt * k3u, k4u = acc(h + dt * k3h, u + dt * k3u);
    const double hn = h + dt / 6 * (k1h + 2 * k2h + 2 * k3h + k4h);
    u += dt / 6 * (k1u + 2 * k2u + 2 * k3u + k4u);
    if (hn < 0) return t + dt * h / (h - hn);  // linear interpolation of the crossing
    h = hn;
    t += dt;
  }
}

TEST(ContactTime, HookeMatchesADirectIntegration) {
  const double kn = 8e6, r = 0.0025, m = 1.8e-4, gamma = 100;
  const double numeric = integrate_contact([&](double h) { return kn * r * h; }, m, gamma, 1.0);
  EXPECT_NEAR(contact_time::hooke(kn, r, m, gamma) / numeric, 1.0, 1e-5);
}

TEST(ContactTime, HertzMatchesTextbookAndADirectIntegration) {
  const double kn = 8e6, r = 0.0025, m = 1.8e-4, v = 2.0;
  // Textbook form with F = (4/3) E* sqrt(R) h^1.5, i.e. E* = 3 kn / 4.
  const double e_star = 0.75 * kn;
  const double textbook = 2.868 * std::pow(m * m / (r * e_star * e_star * v), 0.2);
  EXPECT_NEAR(contact_time::hertz(kn, r, m, v) / textbook, 1.0, 2e-4);
  EXPECT_NEAR(contact_time::hertz_coefficient(), 3.2181, 1e-4);
  const double numeric = integrate_contact([&](double h) { return kn * h * std::sqrt(r * h); }, m, 0.0, v);
  EXPECT_NEAR(contact_time::hertz(kn, r, m, v) / numeric, 1.0, 1e-5);
}

TEST(AutoDt, HookePaperScene) {
  const Scene s = default_scene({"time.dt=auto"});
  const double kn = (4.0 / 3.0) * 1e7 / (2.0 * 0.8);
  const double m = 700 * (4.0 / 3.0) * kPi * 0.005 * 0.005 * 0.005;
  // Same material for walls: the pair (r/2, m/2) and the wall (r, m) give the same k/m.
  const double tc = kPi / std::sqrt(kn * 0.0025 / (0.5 * m) - 2500.0);
  EXPECT_NEAR(shortest_contact_time(s, paper_extent()), tc, 1e-15);
  EXPECT_NEAR(resolve_dt(s, paper_extent()), tc / 15.0, 1e-16);
  EXPECT_NEAR(make_engine_config(s, paper_extent()).dt, tc / 15.0, 1e-16);
  EXPECT_NEAR(resolve_dt(default_scene({"time.dt=auto", "time.dt_safety=0.02"}), paper_extent()), 0.02 * tc, 1e-16);
  // An explicit dt is taken as given.
  EXPECT_EQ(resolve_dt(default_scene(), paper_extent()), 1e-5);
}

// The default dt_safety (src/scene/scene.hpp, kDefaultDtSafety) is t_c/15 with either scheme;
// a given dt_safety is taken for either.
TEST(AutoDt, DefaultSafetyOfBothSchemes) {
  const double tc = shortest_contact_time(default_scene({"time.dt=auto"}), paper_extent());
  EXPECT_EQ(default_scene({"time.dt=auto"}).time.dt_safety, 1.0 / 15.0);
  EXPECT_EQ(default_scene({"time.dt=auto", "integrator.scheme=\"gear6\""}).time.dt_safety, 1.0 / 15.0);
  const Scene verlet = default_scene({"time.dt=auto", "integrator.scheme=\"verlet\""});
  EXPECT_EQ(verlet.time.dt_safety, 1.0 / 15.0);
  EXPECT_NEAR(resolve_dt(verlet, paper_extent()), tc / 15.0, 1e-16);
  EXPECT_EQ(default_scene({"time.dt=auto", "integrator.scheme=\"verlet\"", "time.dt_safety=0.02"}).time.dt_safety,
            0.02);
  EXPECT_EQ(default_scene({"time.dt=auto", "integrator.scheme=\"gear6\"", "time.dt_safety=0.1"}).time.dt_safety, 0.1);
}

TEST(AutoDt, StifferWallsSetTheStep) {
  const Scene s = default_scene({"time.dt=auto", "wall_material.youngs_modulus=4e7"});
  const double knw = (4.0 / 3.0) * 4e7 / (2.0 * 0.8);
  const double m = 700 * (4.0 / 3.0) * kPi * 0.005 * 0.005 * 0.005;
  const double tc_wall = kPi / std::sqrt(knw * 0.005 / m - 2500.0);
  EXPECT_NEAR(shortest_contact_time(s, paper_extent()), tc_wall, 1e-15);
  // Without any wall or bar, only the pair counts.
  Scene no_bar = default_scene({"time.dt=auto", "wall_material.youngs_modulus=4e7", "domain.walls=[]"});
  EXPECT_NEAR(shortest_contact_time(no_bar, paper_extent()), tc_wall, 1e-15) << "the bar is a wall too";
  no_bar.stirrer.reset();
  EXPECT_GT(shortest_contact_time(no_bar, paper_extent()), 1.5 * tc_wall);
}

TEST(AutoDt, HertzPaperScene) {
  const Scene s = default_scene({"time.dt=auto", "contact.normal=hertz"});
  const double kn = (4.0 / 3.0) * 1e7 / (2.0 * 0.8);
  const double m = 700 * (4.0 / 3.0) * kPi * 0.005 * 0.005 * 0.005;
  const double v = std::sqrt(2 * 10 * 0.8);  // fall from the bed's top: 4 m/s
  EXPECT_NEAR(characteristic_speed(s, paper_extent()), v, 1e-15);
  const double e_star = 0.75 * kn;
  const double pair = 2.868 * std::pow(0.25 * m * m / (0.0025 * e_star * e_star * v), 0.2);
  const double wall = 2.868 * std::pow(m * m / (0.005 * e_star * e_star * v), 0.2);
  EXPECT_NEAR(resolve_dt(s, paper_extent()) / (std::min(pair, wall) / 15.0), 1.0, 2e-4);
}

TEST(AutoDt, CharacteristicSpeed) {
  BedExtent e = paper_extent();
  EXPECT_EQ(characteristic_speed(default_scene({"physics.gravity=[0,0,0]"}), e), 1.0) << "clamped at 1 m/s";
  e.vmax = 3;
  EXPECT_EQ(characteristic_speed(default_scene({"physics.gravity=[0,0,0]"}), e), 6.0);
  e.vmax = 0;
  EXPECT_EQ(characteristic_speed(default_scene({"physics.gravity=[0,0,0]", "stirrer.period=0.01"}), e), 20.0);
}

TEST(GuardConfig, LimitsReachTheEngine) {
  const BedExtent e = paper_extent();  // height 0.8 m: characteristic speed sqrt(2 g 0.8) = 4 m/s
  const EngineConfig c = make_engine_config(default_scene(), e);
  EXPECT_EQ(c.guard_overlap, 2.0);
  EXPECT_DOUBLE_EQ(c.guard_speed, kMaxSpeedFactor * 4.0);
  const EngineConfig d = make_engine_config(default_scene({"guard.max_overlap=0.3", "guard.max_speed=7"}), e);
  EXPECT_EQ(d.guard_overlap, 0.3);
  EXPECT_EQ(d.guard_speed, 7.0);
  EXPECT_EQ(make_engine_config(default_scene({"guard.max_speed=0"}), e).guard_speed, 0.0);
}

TEST(TimeStepCheck, PaperStepPassesAndTheFractionsHold) {
  const Scene s = default_scene();
  const BedExtent e = paper_extent();
  // Rayleigh time of r = 5 mm, rho = 700, G = 3e6, nu = 0.2, by hand.
  const double t_r = kPi * 0.005 * std::sqrt(700.0 / 3e6) / (0.1631 * 0.2 + 0.8766);
  const TimeStepCheck paper = check_time_step(s, e, 1e-5);
  EXPECT_NEAR(paper.rayleigh_time, t_r, 1e-15);
  EXPECT_NEAR(paper.contact_time, 2.946e-4, 1e-7);
  EXPECT_EQ(paper.limit_time, std::min(paper.contact_time, paper.rayleigh_time));
  EXPECT_EQ(paper.verdict, TimeStepCheck::ok);
  EXPECT_LT(1e-5 / paper.limit_time, 0.04);
  EXPECT_EQ(check_time_step(s, e, 0.099 * t_r).verdict, TimeStepCheck::ok);
  const TimeStepCheck warn = check_time_step(s, e, 0.15 * t_r);
  EXPECT_EQ(warn.verdict, TimeStepCheck::warn);
  EXPECT_EQ(warn.key, "time.dt");
  const TimeStepCheck refuse = check_time_step(s, e, 0.21 * t_r);
  EXPECT_EQ(refuse.verdict, TimeStepCheck::refuse);
  EXPECT_NE(refuse.message.find("time.dt = "), std::string::npos) << refuse.message;
  EXPECT_NE(refuse.message.find("time.dt_check"), std::string::npos) << refuse.message;
  // dt = "auto" names dt_safety: 1 x t_c is refused.
  const Scene a = default_scene({"time.dt=auto", "time.dt_safety=1"});
  const TimeStepCheck full = check_time_step(a, e, resolve_dt(a, e));
  EXPECT_EQ(full.verdict, TimeStepCheck::refuse);
  EXPECT_EQ(full.key, "time.dt_safety");
  EXPECT_EQ(check_time_step(default_scene({"time.dt=auto"}), e, resolve_dt(default_scene({"time.dt=auto"}), e)).verdict,
            TimeStepCheck::ok);
}

}  // namespace
}  // namespace granmix::test
