// bed_energies (src/driver/observables.cpp), the reference of the settle tests and the source of
// the /timeseries energy columns, against sums written out by hand: kinetic, rotational,
// mass, largest speed, and the order of the sums (gid order, not storage order).
#include <driver/observables.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace granmix {
namespace {

struct Particle {
  std::int64_t gid;
  double m, inertia;
  std::array<double, 3> v, w;
};

HostParticles store_of(const std::vector<Particle>& ps) {
  HostParticles s(static_cast<int>(ps.size()));
  for (int i = 0; i < s.size(); ++i) {
    const Particle& p = ps[static_cast<std::size_t>(i)];
    s.gid(i) = p.gid;
    s.mass(i) = p.m;
    s.inertia(i) = p.inertia;
    s.radius(i) = 0.01;
    for (int a = 0; a < 3; ++a) {
      s.v(i, a) = p.v[a];
      s.w(i, a) = p.w[a];
    }
  }
  return s;
}

TEST(BedEnergies, SumsWrittenOutByHand) {
  // m = 2 kg at |v| = 5 m/s (3, 0, -4): 25 J; m = 0.5 kg at (1, 2, 2), |v| = 3: 2.25 J.
  // Rotational: I = 0.1 kg m^2 at w = (0, 10, 0): 5 J; I = 0.02 at (1, 1, 1): 0.03 J.
  const auto s = store_of({{0, 2.0, 0.1, {3, 0, -4}, {0, 10, 0}}, {1, 0.5, 0.02, {1, 2, 2}, {1, 1, 1}}});
  const BedEnergies e = bed_energies(s);
  EXPECT_DOUBLE_EQ(e.kinetic, 25.0 + 2.25);
  EXPECT_DOUBLE_EQ(e.rotational, 5.0 + 0.03);
  EXPECT_DOUBLE_EQ(e.mass, 2.5);
  EXPECT_DOUBLE_EQ(e.max_speed, 5.0);
}

TEST(BedEnergies, AtRestIsZeroAndAnEmptyBedToo) {
  const auto rest = store_of({{0, 1.0, 0.1, {0, 0, 0}, {0, 0, 0}}, {1, 3.0, 0.2, {0, -0.0, 0}, {0, 0, 0}}});
  const BedEnergies e = bed_energies(rest);
  EXPECT_EQ(e.kinetic, 0.0);
  EXPECT_EQ(e.rotational, 0.0);
  EXPECT_EQ(e.max_speed, 0.0);
  EXPECT_EQ(e.mass, 4.0);
  const BedEnergies none = bed_energies(HostParticles(0));
  EXPECT_EQ(none.kinetic, 0.0);
  EXPECT_EQ(none.mass, 0.0);
}

TEST(BedEnergies, SummedInGidOrderNotStorageOrder) {
  // Kinetic energies 2^53 J (gid 0) and 1 J (gids 1, 2). In gid order, 2^53 + 1 rounds back to
  // 2^53 (ties to even) twice: 2^53. In the storage order below (gids 1, 2, 0) the sum would
  // be 1 + 1 + 2^53 = 2^53 + 2. Rotational alike. Every storage order gives the gid-order sum.
  const double big = std::ldexp(1.0, 53);
  const double v0 = std::ldexp(1.0, 26);  // 1/2 * 4 kg * (2^26 m/s)^2 = 2^53 J
  const Particle p0{0, 4.0, 4.0, {v0, 0, 0}, {0, 0, -v0}};
  const Particle p1{1, 2.0, 2.0, {1, 0, 0}, {0, 0, 1}};
  const Particle p2{2, 2.0, 2.0, {0, -1, 0}, {0, 1, 0}};
  ASSERT_EQ(0.5 * p0.m * p0.v[0] * p0.v[0], big);
  for (const auto& order : std::vector<std::vector<Particle>>{{p0, p1, p2}, {p1, p2, p0}, {p2, p0, p1}, {p1, p0, p2}}) {
    const BedEnergies e = bed_energies(store_of(order));
    EXPECT_EQ(e.kinetic, big) << "first gid " << order[0].gid;
    EXPECT_EQ(e.rotational, big) << "first gid " << order[0].gid;
    EXPECT_EQ(e.mass, 8.0);
  }
  EXPECT_NE(1.0 + 1.0 + big, big);  // the storage-order sum would differ
}

}  // namespace
}  // namespace granmix
