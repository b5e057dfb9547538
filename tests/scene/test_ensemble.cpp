// The ensemble's velocity perturbation: a pure function of (member, id, component), bounded,
// centred, different for different members, and independent of the particles' storage order.
#include <scene/ensemble_perturbation.hpp>
#include <scene/scene.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace granmix {
namespace {

HostParticles bed_of(int n) {
  HostParticles p(n);
  for (int i = 0; i < n; ++i) {
    p.gid(i) = i;
    for (int d = 0; d < 3; ++d) {
      p.v(i, d) = 0.01 * (d + 1);
      p.w(i, d) = 1.0 + d;
      p.x(i, d) = 0.1 * i;
    }
  }
  return p;
}

TEST(EnsemblePerturbation, UnitIsInMinusOneOneAndCentred) {
  double sum = 0, sum_sq = 0, lo = 1, hi = -1;
  const int n = 30000;
  std::set<double> seen;
  for (int i = 0; i < n; ++i) {
    const double u = perturbation_unit(3, i / 3, i % 3);
    ASSERT_GE(u, -1.0);
    ASSERT_LT(u, 1.0);
    lo = std::fmin(lo, u);
    hi = std::fmax(hi, u);
    sum += u;
    sum_sq += u * u;
    seen.insert(u);
  }
  // Uniform on [-1, 1): mean 0 (standard error 1/sqrt(3n) = 0.0033), variance 1/3.
  EXPECT_LT(std::fabs(sum / n), 0.015);
  EXPECT_NEAR(sum_sq / n, 1.0 / 3.0, 0.01);
  EXPECT_LT(lo, -0.999);
  EXPECT_GT(hi, 0.999);
  EXPECT_EQ(seen.size(), static_cast<std::size_t>(n));  // no repeats between ids and components
}

TEST(EnsemblePerturbation, MembersAndComponentsDiffer) {
  int equal_members = 0, equal_components = 0;
  for (int id = 0; id < 1000; ++id) {
    equal_members += perturbation_unit(0, id, 0) == perturbation_unit(1, id, 0);
    equal_components += perturbation_unit(0, id, 0) == perturbation_unit(0, id, 1);
  }
  EXPECT_EQ(equal_members, 0);
  EXPECT_EQ(equal_components, 0);
  EXPECT_EQ(perturbation_unit(7, 42, 2), perturbation_unit(7, 42, 2));
}

TEST(EnsemblePerturbation, KicksOnlyVelocitiesWithinTheAmplitude) {
  const HostParticles before = bed_of(200);
  HostParticles after = bed_of(200);
  const EnsembleSpec e{1e-9, 5};
  perturb_velocities(after, e);
  int moved = 0;
  for (int i = 0; i < 200; ++i)
    for (int d = 0; d < 3; ++d) {
      const double dv = after.v(i, d) - before.v(i, d);
      EXPECT_LE(std::fabs(dv), 1e-9 * (1 + 1e-6));
      moved += dv != 0;
      EXPECT_EQ(after.w(i, d), before.w(i, d));
      EXPECT_EQ(after.x(i, d), before.x(i, d));
    }
  EXPECT_EQ(moved, 600);
}

TEST(EnsemblePerturbation, ZeroAmplitudeLeavesTheStateBitForBit) {
  const HostParticles before = bed_of(50);
  HostParticles after = bed_of(50);
  perturb_velocities(after, EnsembleSpec{0.0, 9});
  for (int i = 0; i < 50; ++i)
    for (int d = 0; d < 3; ++d) EXPECT_EQ(after.v(i, d), before.v(i, d));
}

TEST(EnsemblePerturbation, FollowsTheIdNotTheStoragePlace) {
  HostParticles forward = bed_of(100), reversed(100);
  for (int i = 0; i < 100; ++i) {
    const int j = 99 - i;
    reversed.gid(i) = forward.gid(j);
    for (int d = 0; d < 3; ++d) reversed.v(i, d) = forward.v(j, d);
  }
  const EnsembleSpec e{1e-6, 2};
  perturb_velocities(forward, e);
  perturb_velocities(reversed, e);
  for (int i = 0; i < 100; ++i)
    for (int d = 0; d < 3; ++d) EXPECT_EQ(reversed.v(i, d), forward.v(99 - i, d));
}

}  // namespace
}  // namespace granmix
