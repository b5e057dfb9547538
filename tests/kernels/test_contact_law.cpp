// The contact law as pure functions: values against a hand computation, Newton's third law,
// and exact antisymmetry of the tangential history under i <-> j.
#include <granmix/contact_law.hpp>

#include <gtest/gtest.h>

#include <cmath>

using namespace granmix;

namespace {
const ContactParams kPaper = ContactParams::from_material(1e7, 0.2, 3e6, 100, 100, 0.5);
}

TEST(ContactLaw, StiffnessFromMaterial) {
  // k_n = (4/3) E / (2 (1 - nu)) = (4/3) 1e7 / 1.6;  k_t = (8/3) G / (2 - nu) = (8/3) 3e6 / 1.8.
  EXPECT_NEAR(kPaper.kn, 8333333.333333333, 1e-6);
  EXPECT_NEAR(kPaper.kt, 4444444.444444444, 1e-6);
}

TEST(ContactLaw, HookeStickingHandComputation) {
  const real h = 1e-4, r = 0.005, m = 1e-3, dt = 1e-5;
  const Vec3 n{1, 0, 0}, v{-0.1, 0.02, 0};
  Vec3 delta{0, 0, 0};
  const ContactForce c = evaluate_contact<HookeNormal>(kPaper, h, n, r, m, v, delta, dt);
  // F_n = kn r h - m gamma_n v_n = 8333333.33 * 0.005 * 1e-4 + 1e-3 * 100 * 0.1 = 4.1666667 + 0.01
  EXPECT_NEAR(c.force.x, 4.176666666666667, 1e-12);
  // delta = v_t dt = 2e-7 (y); F_t = -(gamma_t m v_t + kt sqrt(r h) delta)
  //       = -(1e-3 * 100 * 0.02 + 4444444.44 * sqrt(5e-7) * 2e-7) = -(0.002 + 6.285393610547089e-4)
  EXPECT_NEAR(c.force.y, -0.0026285393610547089, 1e-15);
  EXPECT_EQ(c.force.z, 0.0);
  EXPECT_NEAR(delta.y, 2e-7, 1e-22);
  EXPECT_EQ(c.tangential.x, 0.0);
}

TEST(ContactLaw, HertzNormalHandComputation) {
  const real h = 1e-4, r = 0.005, m = 1e-3;
  Vec3 delta{0, 0, 0};
  const ContactForce c = evaluate_contact<HertzNormal>(kPaper, h, {0, 0, 1}, r, m, {0, 0, -0.1}, delta, 1e-5);
  // kn h sqrt(r h) + m gamma v = 8333333.33 * 1e-4 * 7.0710678e-4 + 0.01
  EXPECT_NEAR(c.force.z, 0.5892556509887896 + 0.01, 1e-12);
}

TEST(ContactLaw, SlidingIsCappedAndSpringRescaled) {
  const real h = 1e-4, r = 0.005, m = 1e-3, dt = 1e-5;
  const Vec3 n{0, 1, 0}, v{0.3, 0, 0};
  Vec3 delta{1e-3, 0, 0};  // far beyond the Coulomb limit
  const ContactForce c = evaluate_contact<HookeNormal>(kPaper, h, n, r, m, v, delta, dt);
  const real fn = kPaper.kn * r * h;  // v_n = 0
  EXPECT_NEAR(std::abs(c.tangential.x), kPaper.mu * fn, 1e-12);
  EXPECT_LT(c.tangential.x, 0.0);  // opposes the slip
  // The wound-up spring is shrunk to the cap, keeping its direction.
  const real kt_eff = kPaper.kt * std::sqrt(r * h);
  EXPECT_NEAR(kt_eff * delta.x, kPaper.mu * fn, 1e-12);
  EXPECT_EQ(delta.y, 0.0);
}

TEST(ContactLaw, SlidingNeverGrowsTheSpring) {
  // First touch at a fast slip: the dashpot alone (gamma_t m v_t = 3 N) exceeds the cap
  // (mu kn r h = 2.08 N). The spring keeps its increment v_t dt and is not charged up to the cap.
  const real h = 1e-4, r = 0.005, m = 1e-3, dt = 1e-5;
  Vec3 delta{0, 0, 0};
  const ContactForce c = evaluate_contact<HookeNormal>(kPaper, h, {0, 1, 0}, r, m, {30.0, 0, 0}, delta, dt);
  EXPECT_NEAR(std::abs(c.tangential.x), kPaper.mu * kPaper.kn * r * h, 1e-12);
  EXPECT_LT(c.tangential.x, 0.0);
  EXPECT_NEAR(delta.x, 30.0 * dt, 1e-18);
}

TEST(ContactLaw, TangentialStartFromTouch) {
  // A new contact 5e-7 m deep, approaching at 0.1 m/s: it touched h / -v_n = 5e-6 s ago, half
  // a step of 1e-5 s. "touch" charges the spring for those 5e-6 s, "step" for the whole step.
  const real r = 0.005, m = 1e-3, dt = 1e-5;
  const Vec3 n{1, 0, 0}, v{-0.1, 0.02, 0};
  ContactParams touch = kPaper;
  touch.tangential_from_touch = true;
  const auto first_increment = [&](const ContactParams& p, real h, Vec3 delta, const Vec3& vel) {
    evaluate_contact<HookeNormal>(p, h, n, r, m, vel, delta, dt);
    return delta;
  };
  EXPECT_NEAR(first_increment(touch, 5e-7, {0, 0, 0}, v).y, 0.02 * 5e-6, 1e-22);
  EXPECT_NEAR(first_increment(kPaper, 5e-7, {0, 0, 0}, v).y, 0.02 * dt, 1e-22);
  // Deeper than one step's approach (h / -v_n = 1e-3 s): at most dt.
  EXPECT_EQ(first_increment(touch, 1e-4, {0, 0, 0}, v).y, first_increment(kPaper, 1e-4, {0, 0, 0}, v).y);
  // A contact with a history, or a new one that separates (v_n > 0): the whole step, bit for bit.
  const Vec3 loaded{0, 3e-7, 0};
  EXPECT_EQ(first_increment(touch, 5e-7, loaded, v).y, first_increment(kPaper, 5e-7, loaded, v).y);
  const Vec3 leaving{0.1, 0.02, 0};
  EXPECT_EQ(first_increment(touch, 5e-7, {0, 0, 0}, leaving).y, first_increment(kPaper, 5e-7, {0, 0, 0}, leaving).y);
}

TEST(ContactLaw, HistoryIsRotatedIntoTheTangentPlaneKeepingLength) {
  Vec3 delta{1e-6, 1e-6, 0};  // has a normal component along y
  ContactParams p = kPaper;
  p.mu = 1e9;  // never slides
  evaluate_contact<HookeNormal>(p, 1e-5, {0, 1, 0}, 0.005, 1e-3, {0, 0, 0}, delta, 1e-5);
  EXPECT_NEAR(delta.y, 0.0, 1e-22);
  EXPECT_NEAR(delta.x, std::sqrt(2.0) * 1e-6, 1e-18);
}

TEST(ContactLaw, NewtonThirdLawAndExactAntisymmetry) {
  // Random-ish inputs; the j-side sees n -> -n, v_rel -> -v_rel, delta -> -delta.
  const Vec3 n_raw{0.3, -0.7, 0.2};
  const real len = std::sqrt(norm2(n_raw));
  const Vec3 n = (1.0 / len) * n_raw;
  const Vec3 v{0.013, -0.21, 0.077};
  for (real mu : {0.05, 0.5, 5.0}) {
    ContactParams p = kPaper;
    p.mu = mu;
    Vec3 di{3e-6, 1e-6, -2e-6};
    Vec3 dj = -di;
    for (int step = 0; step < 50; ++step) {
      const ContactForce ci = evaluate_contact<HertzNormal>(p, 2e-4, n, 0.004, 7e-4, v, di, 1e-5);
      const ContactForce cj = evaluate_contact<HertzNormal>(p, 2e-4, -n, 0.004, 7e-4, -v, dj, 1e-5);
      ASSERT_EQ(ci.force.x, -cj.force.x);
      ASSERT_EQ(ci.force.y, -cj.force.y);
      ASSERT_EQ(ci.force.z, -cj.force.z);
      ASSERT_EQ(di.x, -dj.x);
      ASSERT_EQ(di.y, -dj.y);
      ASSERT_EQ(di.z, -dj.z);
    }
  }
}
