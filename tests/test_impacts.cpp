// Binary and wall impacts against analytic answers (spring-dashpot, Hertz, Walton sliding).
#include "backend.hpp"
#include "helpers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <functional>

using namespace granmix;
using namespace granmix::test;

namespace {
const real kPi = 3.14159265358979323846;

struct ImpactRecord {
  int first_contact_step = -1, last_contact_step = -1;
  real max_overlap = 0;
  HostParticles after;
};

//! Steps until the contact has ended; overlap(state) > 0 means touching.
template <class Space>
ImpactRecord run_impact(Simulation<Space>& sim, const std::function<real(const HostParticles&)>& overlap, int max_steps) {
  ImpactRecord rec;
  for (int k = 1; k <= max_steps; ++k) {
    sim.advance(1);
    const HostParticles s = sim.host_state();
    const real h = overlap(s);
    if (h > 0) {
      if (rec.first_contact_step < 0) rec.first_contact_step = k;
      rec.last_contact_step = k;
      rec.max_overlap = std::max(rec.max_overlap, h);
    } else if (rec.first_contact_step >= 0) {
      rec.after = s;
      return rec;
    }
  }
  ADD_FAILURE() << "contact did not end within " << max_steps << " steps";
  return rec;
}

real pair_overlap(const HostParticles& s) {
  const Vec3 d = load(s.x, 0) - load(s.x, 1);
  return s.radius(0) + s.radius(1) - std::sqrt(norm2(d));
}
int row_of(const HostParticles& s, GlobalId g) {
  for (int i = 0; i < s.size(); ++i)
    if (s.gid(i) == g) return i;
  return -1;
}
}  // namespace

TEST(Impact, HookeHeadOnRestitutionAndDuration) {
  on_backend([](auto space) {
    using Space = decltype(space);
    const real r = 0.01, v0 = 0.5, density = 700;
    EngineConfig c = paper_config();
    c.gravity = {0, 0, 0};
    c.grid_lo = {-0.1, -0.1, -0.1};
    c.grid_hi = {0.1, 0.1, 0.1};
    Simulation<Space> sim(c, make_store({{{-r - 1e-4, 0, 0}, {v0, 0, 0}, {0, 0, 0}, r}, {{r + 1e-4, 0, 0}, {-v0, 0, 0}, {0, 0, 0}, r}}, density));
    const ImpactRecord rec = run_impact(sim, pair_overlap, 20000);

    // Analytic spring-dashpot: m* h'' = -k h - m* gamma h', k = kn r*.
    const real m = density * 4.0 / 3.0 * kPi * r * r * r;
    const real k = c.particle.kn * (r / 2), m_eff = m / 2;
    const real w0 = std::sqrt(k / m_eff), zeta = c.particle.gamma_n / (2 * w0);
    const real tc = kPi / (w0 * std::sqrt(1 - zeta * zeta));
    const real e_analytic = std::exp(-c.particle.gamma_n * tc / 2);

    const int a = row_of(rec.after, 0), b = row_of(rec.after, 1);
    const real e = (rec.after.v(b, 0) - rec.after.v(a, 0)) / (2 * v0);
    const real duration = (rec.last_contact_step - rec.first_contact_step + 1) * c.dt;
    RecordProperty("restitution_rel_error", std::to_string(std::abs(e / e_analytic - 1)));
    std::printf("Hooke head-on: e = %.6f analytic %.6f (rel err %.2e); t_c = %.4e s analytic %.4e s (dt %.0e)\n", e,
                e_analytic, std::abs(e / e_analytic - 1), duration, tc, c.dt);
    // The scheme delivers 1.1e-3 at this dt (t_c / 59: the contact starts and ends within a
    // step, a first-order error); 0.5 % would be 17 % of the energy loss (1 - e = 0.029).
    EXPECT_NEAR(e / e_analytic, 1.0, 1.5e-3);
    EXPECT_NEAR(duration, tc, c.dt);
  });
}

TEST(Impact, HertzElasticMaxOverlapAndDuration) {
  on_backend([](auto space) {
    using Space = decltype(space);
    const real r = 0.01, v0 = 0.5, density = 700;
    EngineConfig c = paper_config();
    c.law = NormalLaw::hertz;
    c.particle.gamma_n = c.particle.gamma_t = 0;
    c.gravity = {0, 0, 0};
    c.grid_lo = {-0.1, -0.1, -0.1};
    c.grid_hi = {0.1, 0.1, 0.1};
    c.dt = 2e-6;
    Simulation<Space> sim(c, make_store({{{-r - 1e-5, 0, 0}, {v0, 0, 0}, {0, 0, 0}, r}, {{r + 1e-5, 0, 0}, {-v0, 0, 0}, {0, 0, 0}, r}}, density));
    const ImpactRecord rec = run_impact(sim, pair_overlap, 200000);

    // F = kn sqrt(R*) h^1.5: energy gives h_max = (5 m* v^2 / (4 kn sqrt(R*)))^(2/5),
    // duration t_c = 2.9432 h_max / v (v the relative approach speed).
    const real m = density * 4.0 / 3.0 * kPi * r * r * r;
    const real m_eff = m / 2, r_eff = r / 2, v = 2 * v0;
    const real hmax = std::pow(5 * m_eff * v * v / (4 * c.particle.kn * std::sqrt(r_eff)), 0.4);
    const real tc = 2.9432 * hmax / v;
    const real duration = (rec.last_contact_step - rec.first_contact_step + 1) * c.dt;
    std::printf("Hertz elastic: h_max = %.6e m analytic %.6e (rel err %.2e); t_c = %.5e s analytic %.5e s (dt %.0e)\n",
                rec.max_overlap, hmax, std::abs(rec.max_overlap / hmax - 1), duration, tc, c.dt);
    EXPECT_NEAR(rec.max_overlap / hmax, 1.0, 0.01);
    EXPECT_NEAR(duration, tc, c.dt);
    const int a = row_of(rec.after, 0), b = row_of(rec.after, 1);
    EXPECT_NEAR((rec.after.v(b, 0) - rec.after.v(a, 0)) / v, 1.0, 1e-3);  // elastic
  });
}

namespace {
template <class Space>
HostParticles wall_impact(EngineConfig c, real vt, real vn, real r, ImpactRecord* out = nullptr, int steps_after = 0) {
  c.gravity = {0, 0, 0};
  c.planes.position[2] = 0;  // floor y-
  c.planes.active[2] = true;
  c.grid_lo = {-0.5, -0.1, -0.5};
  c.grid_hi = {0.5, 0.5, 0.5};
  Simulation<Space> sim(c, make_store({{{0, r + 1e-5, 0}, {vt, -vn, 0}, {0, 0, 0}, r}}, 700));
  ImpactRecord rec = run_impact(sim, [](const HostParticles& s) { return s.radius(0) - s.x(0, 1); }, 100000);
  if (steps_after > 0) {
    sim.advance(steps_after);
    rec.after = sim.host_state();
  }
  if (out) *out = rec;
  return rec.after;
}
}  // namespace

TEST(Impact, SphereOnWallNormalRestitution) {
  on_backend([](auto space) {
    using Space = decltype(space);
    EngineConfig c = paper_config();
    const real r = 0.01, vn = 0.5;
    ImpactRecord rec;
    const HostParticles after = wall_impact<Space>(c, 0.0, vn, r, &rec);
    const real m = 700 * 4.0 / 3.0 * kPi * r * r * r;
    const real w0 = std::sqrt(c.wall.kn * r / m), zeta = c.wall.gamma_n / (2 * w0);
    const real tc = kPi / (w0 * std::sqrt(1 - zeta * zeta));
    const real e_analytic = std::exp(-c.wall.gamma_n * tc / 2);
    const real e = after.v(0, 1) / vn;
    std::printf("Sphere-wall normal: e = %.6f analytic %.6f (rel err %.2e)\n", e, e_analytic, std::abs(e / e_analytic - 1));
    EXPECT_NEAR(e / e_analytic, 1.0, 1.5e-3);  // measured 1.1e-3, as the pair's
    EXPECT_NEAR((rec.last_contact_step - rec.first_contact_step + 1) * c.dt, tc, c.dt);
    EXPECT_EQ(after.v(0, 0), 0.0);
    EXPECT_EQ(after.w(0, 2), 0.0);
  });
}

TEST(Impact, SphereOnWallObliqueSlidingMatchesWalton) {
  on_backend([](auto space) {
    using Space = decltype(space);
    EngineConfig c = paper_config();
    c.wall.mu = 0.3;
    const real r = 0.01, vn = 0.5;
    for (const real ratio : {2.5, 4.0, 6.0}) {
      // Rigid-body theory slides throughout for v_t >= 3.5 mu (1 + e) v_n. With the paper's
      // tangential stiffness k_t sqrt(r h), about 20 times softer than the Hooke normal
      // spring here, the spring does not reach the Coulomb limit in mid-contact until v_t is
      // about twice that (at 1.5 times: v_t' 2.4% and omega' 11% off Walton), as in
      // Maw-Barber-Fawcett theory with compliance; gross sliding is tested above it.
      const real vt = ratio * 3.5 * c.wall.mu * 2 * vn;
      const HostParticles after = wall_impact<Space>(c, vt, vn, r);
      const real e = after.v(0, 1) / vn;
      const real vt_walton = vt - c.wall.mu * (1 + e) * vn;
      const real w_walton = -2.5 * c.wall.mu * (1 + e) * vn / r;
      std::printf("Oblique sliding vt/vn=%.2f: vt' = %.6f Walton %.6f (rel %.2e); w' = %.4f Walton %.4f (rel %.2e)\n", vt / vn,
                  after.v(0, 0), vt_walton, std::abs(after.v(0, 0) / vt_walton - 1), after.w(0, 2), w_walton,
                  std::abs(after.w(0, 2) / w_walton - 1));
      EXPECT_NEAR(after.v(0, 0) / vt_walton, 1.0, 0.01);
      EXPECT_NEAR(after.w(0, 2) / w_walton, 1.0, 0.01);
    }
  });
}

TEST(Impact, SphereOnWallObliqueStickingRollsAway) {
  // Below the sliding threshold the contact point comes (nearly) to rest: rigid-body theory
  // gives v_t' = (5/7) v_t with omega' = -v_t'/r; tangential compliance makes it approximate.
  on_backend([](auto space) {
    using Space = decltype(space);
    EngineConfig c = paper_config();
    c.wall.mu = 0.8;
    const real r = 0.01, vn = 0.5, vt = 0.2;
    const HostParticles after = wall_impact<Space>(c, vt, vn, r);
    const real slip = after.v(0, 0) + after.w(0, 2) * r;  // contact-point velocity
    std::printf("Oblique sticking: v_t' / v_t = %.4f (rigid 5/7 = %.4f), slip / v_t = %.4f\n", after.v(0, 0) / vt, 5.0 / 7.0,
                slip / vt);
    EXPECT_LT(std::abs(slip), 0.35 * vt);
    EXPECT_GT(after.v(0, 0), 0.0);
    EXPECT_LT(after.v(0, 0), vt);
  });
}

TEST(Impact, WallHistoryIsErasedWhenTheSphereLeaves) {
  // A sticking oblique impact winds up the floor slot's tangential spring; once the sphere has
  // bounced off, far from every wall and the bar, nothing of it may remain (a later contact
  // would start pre-loaded). The force kernel skips particles with no wall work, and must not
  // skip this one on the step it leaves.
  on_backend([](auto space) {
    using Space = decltype(space);
    EngineConfig c = paper_config();
    c.wall.mu = 0.8;
    ImpactRecord rec;
    // A few steps on: the first step after the contact predicts from a still-touching state.
    const HostParticles after = wall_impact<Space>(c, 0.2, 0.5, 0.01, &rec, 5);
    ASSERT_GT(after.x(0, 1), after.radius(0));
    ASSERT_GT(rec.last_contact_step, rec.first_contact_step);
    for (int s = 0; s < kWallSlots; ++s)
      for (int d = 0; d < 3; ++d) EXPECT_EQ(after.wall_history(0, s, d), 0.0) << "slot " << s << " component " << d;
  });
}

TEST(Impact, ObliquePairConservesMomentumAndAngularMomentum) {
  // Newton's third law for force and torque (through the conservation laws): in a frictional, oblique pair collision (no
  // gravity, no walls) linear momentum and angular momentum about the origin (orbital plus
  // spin) are conserved, since the pair forces are opposite and act at one contact point.
  on_backend([](auto space) {
    using Space = decltype(space);
    EngineConfig c = paper_config();
    c.gravity = {0, 0, 0};
    c.grid_lo = {-0.1, -0.1, -0.1};
    c.grid_hi = {0.1, 0.1, 0.1};
    const real r1 = 0.01, r2 = 0.006;
    Simulation<Space> sim(c, make_store({{{-0.0111, 0.004, 0.001}, {0.6, -0.1, 0.05}, {3, -7, 11}, r1},
                                         {{0.0061, -0.003, 0.0}, {-0.4, 0.2, 0.0}, {-20, 5, 2}, r2}},
                                        700));
    auto momenta = [](const HostParticles& s, Vec3& p, Vec3& l) {
      p = {0, 0, 0};
      l = {0, 0, 0};
      for (int i = 0; i < s.size(); ++i) {
        p = p + s.mass(i) * load(s.v, i);
        l = l + s.mass(i) * cross(load(s.x, i), load(s.v, i)) + s.inertia(i) * load(s.w, i);
      }
    };
    Vec3 p0, l0, p1, l1;
    momenta(sim.host_state(), p0, l0);
    const ImpactRecord rec = run_impact(sim, pair_overlap, 20000);
    ASSERT_GT(rec.last_contact_step - rec.first_contact_step, 10);
    momenta(rec.after, p1, l1);
    const real pscale = std::sqrt(norm2(p0)) + 1e-30, lscale = std::sqrt(norm2(l0));
    EXPECT_LT(std::sqrt(norm2(p1 - p0)) / pscale, 1e-12);
    std::printf("dt %.1e: |dp|/|p| = %.2e, |dL|/|L| = %.2e\n", c.dt, std::sqrt(norm2(p1 - p0)) / pscale, std::sqrt(norm2(l1 - l0)) / lscale);
    // Angular momentum is conserved only to the integrator's accuracy (the spin uses the
    // first-order Gear set, the orbit the second-order one): measured 1.2e-5 at dt = 1e-5,
    // 2.0e-6 at 2.5e-6. A torque off by a factor of two gives about 1e-2.
    EXPECT_LT(std::sqrt(norm2(l1 - l0)) / lscale, 1e-4);
    // The collision did exchange spin (friction acted), so the check is not vacuous.
    EXPECT_GT(std::abs(rec.after.w(row_of(rec.after, 1), 2) - 2.0), 0.1);
  });
}
