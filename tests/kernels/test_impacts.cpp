// Binary and wall impacts against analytic answers (spring-dashpot, Hertz, Walton sliding) and,
// for the oblique sticking impact, against an independent integration of the contact model.
#include "backend.hpp"
#include "helpers.hpp"
#include "impact_reference.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <vector>

using namespace granmix;
using namespace granmix::test;

namespace {

struct ImpactRecord {
  int first_contact_step = -1, last_contact_step = -1;
  real max_overlap = 0;
  HostParticles after;
};

//! Steps until the contact has ended; overlap(state) > 0 means touching.
template <class Space>
ImpactRecord run_impact(Simulation<Space>& sim, const std::function<real(const HostParticles&)>& overlap,
                        int max_steps) {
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
  // Both integrators, within the same bounds at the paper's dt.
  for (const TimeScheme scheme : {TimeScheme::gear6, TimeScheme::verlet})
    on_backend([scheme](auto space) {
      using Space = decltype(space);
      const real r = 0.01, v0 = 0.5, density = 700;
      EngineConfig c = paper_config();
      c.scheme = scheme;
      c.gravity = {0, 0, 0};
      c.grid_lo = {-0.1, -0.1, -0.1};
      c.grid_hi = {0.1, 0.1, 0.1};
      Simulation<Space> sim(
          c, make_store({{{-r - 1e-4, 0, 0}, {v0, 0, 0}, {0, 0, 0}, r}, {{r + 1e-4, 0, 0}, {-v0, 0, 0}, {0, 0, 0}, r}},
                        density));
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
      std::printf("Hooke head-on (%s): e = %.6f analytic %.6f (rel err %.2e); t_c = %.4e s analytic %.4e s (dt %.0e)\n",
                  scheme == TimeScheme::verlet ? "verlet" : "gear6", e, e_analytic, std::abs(e / e_analytic - 1),
                  duration, tc, c.dt);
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
    Simulation<Space> sim(
        c, make_store({{{-r - 1e-5, 0, 0}, {v0, 0, 0}, {0, 0, 0}, r}, {{r + 1e-5, 0, 0}, {-v0, 0, 0}, {0, 0, 0}, r}},
                      density));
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
//! A floor (the y- plane at 0) and no gravity.
EngineConfig floor_config(EngineConfig c) {
  c.gravity = {0, 0, 0};
  c.planes.position[2] = 0;  // floor y-
  c.planes.active[2] = true;
  c.grid_lo = {-0.5, -0.1, -0.5};
  c.grid_hi = {0.5, 0.5, 0.5};
  return c;
}
//! One sphere of radius r, `gap` above the floor, moving at (vt, -vn).
HostParticles sphere_above_floor(real vt, real vn, real r, real gap) {
  return make_store({{{0, r + gap, 0}, {vt, -vn, 0}, {0, 0, 0}, r}}, 700);
}
real floor_overlap(const HostParticles& s) { return s.radius(0) - s.x(0, 1); }

template <class Space>
HostParticles wall_impact(EngineConfig c, real vt, real vn, real r, ImpactRecord* out = nullptr, int steps_after = 0) {
  Simulation<Space> sim(floor_config(c), sphere_above_floor(vt, vn, r, 1e-5));
  ImpactRecord rec = run_impact(sim, floor_overlap, 100000);
  if (steps_after > 0) {
    sim.advance(steps_after);
    rec.after = sim.host_state();
  }
  if (out) *out = rec;
  return rec.after;
}

//! The state on the first step without contact, as wall_impact returns it, with the first
//! `unread_steps` steps (ending inside the contact) in one call: reading the state back costs more
//! than a step, and advancing in pieces is bitwise the same (test_restart.cpp).
template <class Space>
HostParticles floor_rebound(const EngineConfig& c, real vt, real vn, real r, real gap, std::int64_t unread_steps) {
  Simulation<Space> sim(floor_config(c), sphere_above_floor(vt, vn, r, gap));
  sim.advance(unread_steps);
  EXPECT_GT(floor_overlap(sim.host_state()), 0) << "not in contact after " << unread_steps << " steps";
  return run_impact(sim, floor_overlap, 100000).after;
}
}  // namespace

TEST(Impact, SphereOnWallNormalRestitution) {
  for (const TimeScheme scheme : {TimeScheme::gear6, TimeScheme::verlet})
    on_backend([scheme](auto space) {
      using Space = decltype(space);
      EngineConfig c = paper_config();
      c.scheme = scheme;
      const real r = 0.01, vn = 0.5;
      ImpactRecord rec;
      const HostParticles after = wall_impact<Space>(c, 0.0, vn, r, &rec);
      const real m = 700 * 4.0 / 3.0 * kPi * r * r * r;
      const real w0 = std::sqrt(c.wall.kn * r / m), zeta = c.wall.gamma_n / (2 * w0);
      const real tc = kPi / (w0 * std::sqrt(1 - zeta * zeta));
      const real e_analytic = std::exp(-c.wall.gamma_n * tc / 2);
      const real e = after.v(0, 1) / vn;
      std::printf("Sphere-wall normal (%s): e = %.6f analytic %.6f (rel err %.2e)\n",
                  scheme == TimeScheme::verlet ? "verlet" : "gear6", e, e_analytic, std::abs(e / e_analytic - 1));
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
      std::printf("Oblique sliding vt/vn=%.2f: vt' = %.6f Walton %.6f (rel %.2e); w' = %.4f Walton %.4f (rel %.2e)\n",
                  vt / vn, after.v(0, 0), vt_walton, std::abs(after.v(0, 0) / vt_walton - 1), after.w(0, 2), w_walton,
                  std::abs(after.w(0, 2) / w_walton - 1));
      EXPECT_NEAR(after.v(0, 0) / vt_walton, 1.0, 0.01);
      EXPECT_NEAR(after.w(0, 2) / w_walton, 1.0, 0.01);
    }
  });
}

namespace {
//! Engine minus reference rebound, in units of the incoming tangential speed.
struct ReboundDifference {
  real vt = 0;      //!< centre's tangential velocity
  real spin_r = 0;  //!< spin times radius
  real slip = 0;    //!< contact-point velocity, v_t + omega r
};

ReboundDifference mean(const std::vector<ReboundDifference>& d) {
  ReboundDifference m;
  for (const ReboundDifference& x : d) {
    m.vt += x.vt / d.size();
    m.spin_r += x.spin_r / d.size();
    m.slip += x.slip / d.size();
  }
  return m;
}

//! The engine's rebound minus the reference's (in v_t units) for `onsets` first touches spread
//! evenly over one step of length `step`, none on a step (where rounding would pick the side).
template <class Space>
std::vector<ReboundDifference> sticking_rebound_differences(EngineConfig c, real step, real vt, real vn, real r,
                                                            const reference::Rebound& ref, int onsets) {
  c.dt = step;
  std::vector<ReboundDifference> out;
  for (int j = 0; j < onsets; ++j) {
    const real gap = vn * step * (2 + (j + 0.5) / onsets);  // first touch between steps 2 and 3
    // The engine's contact lasts the reference's within a step: 80 % of it in one call.
    const auto unread = static_cast<std::int64_t>((gap / vn + 0.8 * ref.duration) / step);
    const HostParticles after = floor_rebound<Space>(c, vt, vn, r, gap, unread);
    const real slip = after.v(0, 0) + after.w(0, 2) * r;  // contact-point velocity
    out.push_back({(after.v(0, 0) - ref.vt) / vt, (after.w(0, 2) - ref.spin) * r / vt, (slip - ref.slip) / vt});
  }
  return out;
}
}  // namespace

TEST(Impact, SphereOnWallObliqueStickingRollsAway) {
  // Below the sliding threshold the contact point nearly comes to rest (rigid-body theory:
  // v_t' = (5/7) v_t, omega' = -v_t' / r), but with the tangential spring's compliance the rebound
  // depends on the whole contact, so it is compared against an independent integration of the
  // same model (impact_reference.hpp), which leaves with v_t'/v_t = 0.79738, omega' r/v_t = -0.50485,
  // slip/v_t = 0.29253. There the contact sticks until about 6 us before release and slides for
  // about 3 us, less than the engine's step: the engine does not resolve that slide, and the
  // shrink rule moves the reference by only 1e-4 v_t, so this impact checks the tangential spring,
  // its dashpot, the lever, the torque and the inertia; the cap is the sliding test's.
  on_backend([](auto space) {
    using Space = decltype(space);
    EngineConfig c = paper_config();
    c.wall.mu = 0.8;
    const real r = 0.01, vn = 0.5, vt = 0.2;
    // The paper's material as paper_config() sets it (walls of the particles' material), restated
    // so that the reference's coefficients do not come through ContactParams: a wrong k_t or
    // gamma_t there must show.
    const auto model = reference::SphereOnWall::solid(r, 700, 1e7, 0.2, 3e6, 100, 100, c.wall.mu);
    const real dt = c.dt;  // t_c / 59

    // Halving the reference's step from dt/200 moves the rebound by 7e-9 v_t at most (measured):
    // converged five orders below the engine's differences.
    const reference::Rebound ref = reference::oblique_rebound(model, vt, vn, dt / 200);
    const reference::Rebound ref_half = reference::oblique_rebound(model, vt, vn, dt / 400);
    std::printf(
        "Oblique sticking reference: v_t'/v_t = %.6f, omega' r/v_t = %.6f, slip/v_t = %.6f (rigid 5/7 = %.4f); "
        "halving its step moves them by %.1e %.1e %.1e\n",
        ref.vt / vt, ref.spin * r / vt, ref.slip / vt, 5.0 / 7.0, (ref_half.vt - ref.vt) / vt,
        (ref_half.spin - ref.spin) * r / vt, (ref_half.slip - ref.slip) / vt);
    EXPECT_NEAR(ref_half.vt, ref.vt, 1e-7 * vt);
    EXPECT_NEAR(ref_half.spin * r, ref.spin * r, 1e-7 * vt);
    EXPECT_NEAR(ref_half.slip, ref.slip, 1e-7 * vt);
    // Its normal part is the damped oscillator's (12 digits measured).
    const real w0 = std::sqrt(model.kn * r / model.mass), zeta = model.gamma_n / (2 * w0);
    const real tc = kPi / (w0 * std::sqrt(1 - zeta * zeta));
    EXPECT_NEAR(ref.duration / tc, 1.0, 1e-9);
    EXPECT_NEAR(ref.vn / vn, std::exp(-model.gamma_n * tc / 2), 1e-9);

    // The engine's difference depends on where the first touch falls between two steps (the
    // contact is seen up to a step late, and its dashpots switch on with a jump): over one step of
    // onsets at the default dt it runs from +2e-4 to -4.0e-3 v_t in v_t', the extreme for a touch
    // just before a step. So the impact is run from onsets spread evenly over one step, none on a
    // step, where rounding would pick the side.
    const int onsets = 6;
    auto engine_differences = [&](real step) {
      return sticking_rebound_differences<Space>(c, step, vt, vn, r, ref, onsets);
    };
    const std::vector<ReboundDifference> at_dt = engine_differences(dt), at_half = engine_differences(dt / 2);
    const ReboundDifference mean_dt = mean(at_dt), mean_half = mean(at_half);
    for (int j = 0; j < onsets; ++j)
      std::printf(
          "  onset %d/%d, engine - reference (v_t units): v_t' %+.2e, omega' r %+.2e, slip %+.2e at dt; "
          "%+.2e, %+.2e, %+.2e at dt/2\n",
          j, onsets, at_dt[j].vt, at_dt[j].spin_r, at_dt[j].slip, at_half[j].vt, at_half[j].spin_r, at_half[j].slip);
    std::printf("  mean over the onsets: %+.3e %+.3e %+.3e at dt, %+.3e %+.3e %+.3e at dt/2\n", mean_dt.vt,
                mean_dt.spin_r, mean_dt.slip, mean_half.vt, mean_half.spin_r, mean_half.slip);

    // Each rebound at dt within twice the largest difference measured over the onsets (3.95e-3,
    // 9.88e-3, 1.38e-2). For scale, the mean difference of an engine with k_t doubled is -0.12,
    // -0.30, -0.41, with gamma_t doubled -0.025, -0.063, -0.088, and with gamma_t 1.25 times
    // -0.008, -0.020, -0.028.
    for (int j = 0; j < onsets; ++j) {
      EXPECT_LT(std::abs(at_dt[j].vt), 8e-3) << "onset " << j;
      EXPECT_LT(std::abs(at_dt[j].spin_r), 2e-2) << "onset " << j;
      EXPECT_LT(std::abs(at_dt[j].slip), 3e-2) << "onset " << j;
    }
    // The mean over the onsets within twice its measured value (-1.72e-3, -4.24e-3, -5.96e-3)...
    EXPECT_LT(std::abs(mean_dt.vt), 3.5e-3);
    EXPECT_LT(std::abs(mean_dt.spin_r), 8.5e-3);
    EXPECT_LT(std::abs(mean_dt.slip), 1.2e-2);
    // ...and halving at dt/2 (measured 0.52 for all three): the engine converges to the reference at
    // first order, where an error in the model leaves an offset (ratios 0.90 to 0.99 for the breaks
    // above).
    EXPECT_NEAR(mean_half.vt / mean_dt.vt, 0.5, 0.12);
    EXPECT_NEAR(mean_half.spin_r / mean_dt.spin_r, 0.5, 0.12);
    EXPECT_NEAR(mean_half.slip / mean_dt.slip, 0.5, 0.12);
  });
}

TEST(Impact, SphereOnWallObliqueStickingTangentialStartFromTouch) {
  // The sticking impact above, with contact.tangential_start = "touch" (the first step charges
  // the spring for the time since the touch, not the whole step), for both schemes: closer to
  // the same independent reference than "step", and still converging to it as dt halves.
  on_backend([](auto space) {
    using Space = decltype(space);
    for (const TimeScheme scheme : {TimeScheme::gear6, TimeScheme::verlet}) {
      EngineConfig step = paper_config();
      step.scheme = scheme;
      step.wall.mu = 0.8;
      EngineConfig touch = step;
      touch.wall.tangential_from_touch = true;
      const real r = 0.01, vn = 0.5, vt = 0.2, dt = step.dt;
      const auto model = reference::SphereOnWall::solid(r, 700, 1e7, 0.2, 3e6, 100, 100, step.wall.mu);
      const reference::Rebound ref = reference::oblique_rebound(model, vt, vn, dt / 200);
      const int onsets = 6;
      const ReboundDifference s1 = mean(sticking_rebound_differences<Space>(step, dt, vt, vn, r, ref, onsets));
      const ReboundDifference t1 = mean(sticking_rebound_differences<Space>(touch, dt, vt, vn, r, ref, onsets));
      const ReboundDifference t2 = mean(sticking_rebound_differences<Space>(touch, dt / 2, vt, vn, r, ref, onsets));
      std::printf(
          "%s, mean over the onsets (v_t units): step %+.3e %+.3e %+.3e; touch %+.3e %+.3e %+.3e at dt, "
          "%+.3e %+.3e %+.3e at dt/2\n",
          scheme == TimeScheme::gear6 ? "gear6" : "verlet", s1.vt, s1.spin_r, s1.slip, t1.vt, t1.spin_r, t1.slip, t2.vt,
          t2.spin_r, t2.slip);
      // Measured (mean spin r, slip; v_t units): Gear-6 step -4.24e-3, -5.96e-3, touch +1.78e-3,
      // +2.47e-3 (0.42 of step), at dt/2 +8.26e-4, +1.15e-3 (0.46); Verlet step -6.62e-3,
      // -9.28e-3, touch -5.61e-4, -7.86e-4 (0.085 of step), at dt/2 -4.87e-4, -6.81e-4 (0.87:
      // near the floor where the reference's model and the engine's differ by more than the
      // touch's remaining error).
      EXPECT_LT(std::abs(t1.spin_r), 0.6 * std::abs(s1.spin_r));
      EXPECT_LT(std::abs(t1.slip), 0.6 * std::abs(s1.slip));
      EXPECT_LT(std::abs(t2.spin_r), 0.95 * std::abs(t1.spin_r));
      EXPECT_LT(std::abs(t2.slip), 0.95 * std::abs(t1.slip));
    }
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
  // Newton's third law for force and torque (through the conservation laws): in a frictional, oblique pair collision
  // (no gravity, no walls) linear momentum and angular momentum about the origin (orbital plus spin) are conserved,
  // since the pair forces are opposite and act at one contact point.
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
    std::printf("dt %.1e: |dp|/|p| = %.2e, |dL|/|L| = %.2e\n", c.dt, std::sqrt(norm2(p1 - p0)) / pscale,
                std::sqrt(norm2(l1 - l0)) / lscale);
    // Angular momentum is conserved only to the integrator's accuracy (the spin uses the
    // first-order Gear set, the orbit the second-order one): measured 1.2e-5 at dt = 1e-5,
    // 2.0e-6 at 2.5e-6. A torque off by a factor of two gives about 1e-2.
    EXPECT_LT(std::sqrt(norm2(l1 - l0)) / lscale, 1e-4);
    // The collision did exchange spin (friction acted), so the check is not vacuous.
    EXPECT_GT(std::abs(rec.after.w(row_of(rec.after, 1), 2) - 2.0), 0.1);
  });
}
