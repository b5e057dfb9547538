// Particle-bar geometry: the closest point on the box against a brute-force reference
// (the nearest of the six face rectangles) for points around faces, edges and corners.
#include <granmix/walls.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace granmix;

namespace {
// Distance from p to the closest point of face k (a rectangle), computed per face.
Vec3 closest_on_face(const BarState& b, int k, const Vec3& p) {
  const real lo[3] = {b.lo.x, b.lo.y, b.lo.z}, hi[3] = {b.hi.x, b.hi.y, b.hi.z};
  const real pp[3] = {p.x, p.y, p.z};
  real q[3];
  const int axis = k / 2;
  for (int a = 0; a < 3; ++a)
    q[a] = a == axis ? (k % 2 == 0 ? lo[a] : hi[a]) : std::fmin(std::fmax(pp[a], lo[a]), hi[a]);
  return {q[0], q[1], q[2]};
}
}  // namespace

TEST(BarGeometry, ClosestPointMatchesBruteForce) {
  BarState bar;
  bar.lo = {0.03, 0.0, 0.0};
  bar.hi = {0.07, 0.05, 0.2};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<real> u(-0.03, 0.03);
  int outside = 0, inside = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    // Sample around the box so faces, edges and corners all occur.
    const Vec3 p{0.05 + (trial % 3 - 1) * 0.02 + u(rng), 0.025 + ((trial / 3) % 3 - 1) * 0.025 + u(rng),
                 0.1 + ((trial / 9) % 3 - 1) * 0.1 + u(rng)};
    const bool in =
        p.x > bar.lo.x && p.x < bar.hi.x && p.y > bar.lo.y && p.y < bar.hi.y && p.z > bar.lo.z && p.z < bar.hi.z;
    real best = 1e300;
    Vec3 best_q{0, 0, 0};
    for (int k = 0; k < 6; ++k) {
      const Vec3 q = closest_on_face(bar, k, p);
      const real d = std::sqrt(norm2(p - q));
      if (d < best) {
        best = d;
        best_q = q;
      }
    }
    const BodyContact c = bar.closest(p);
    if (in) {
      ++inside;
      EXPECT_NEAR(c.distance, -best, 1e-14);
      // Leaving along the normal by the depth reaches the surface point.
      const Vec3 exit = p + best * c.normal;
      EXPECT_NEAR(std::sqrt(norm2(exit - best_q)), 0.0, 1e-12);
    } else {
      ++outside;
      ASSERT_NEAR(c.distance, best, 1e-14);
      const Vec3 expected_n = (1.0 / best) * (p - best_q);
      EXPECT_NEAR(c.normal.x, expected_n.x, 1e-12);
      EXPECT_NEAR(c.normal.y, expected_n.y, 1e-12);
      EXPECT_NEAR(c.normal.z, expected_n.z, 1e-12);
    }
  }
  EXPECT_GT(inside, 100);
  EXPECT_GT(outside, 10000);
}

TEST(BarGeometry, TriangleWaveMotion) {
  BarMotion m;
  m.size = {0.04, 0.05, 0.2};
  m.origin = {0.03, 0, 0};
  m.stroke = 0.1;
  m.period = 20;
  EXPECT_NEAR(m.at(0, true).lo.x, 0.03, 1e-15);
  EXPECT_NEAR(m.at(5, true).lo.x, 0.08, 1e-15);
  EXPECT_NEAR(m.at(10, true).lo.x, 0.13, 1e-15);
  EXPECT_NEAR(m.at(15, true).lo.x, 0.08, 1e-15);
  EXPECT_NEAR(m.at(25, true).lo.x, 0.08, 1e-13);
  EXPECT_NEAR(m.at(5, true).velocity.x, 0.01, 1e-15);
  EXPECT_NEAR(m.at(15, true).velocity.x, -0.01, 1e-15);
  EXPECT_EQ(m.at(5, false).lo.x, 0.03);
  EXPECT_EQ(m.at(5, false).velocity.x, 0.0);
}

TEST(BarGeometry, ACentreInsideNeverLeavesThroughAFaceOnAWall) {
  // The paper's bar: on the floor, spanning the box across z.
  PlaneWalls planes;
  const real pos[6] = {0.0, 0.2, 0.0, 0.4, 0.0, 0.2};
  for (int k = 0; k < 6; ++k) {
    planes.position[k] = pos[k];
    planes.active[k] = k != 3;  // open top
  }
  BarState bar;
  bar.lo = {0.03, 0.0, 0.0};
  bar.hi = {0.07, 0.05, 0.2};
  const BarState unmarked = bar;
  bar.mark_faces_on(planes);
  EXPECT_FALSE(bar.face_on_wall[0] || bar.face_on_wall[1] || bar.face_on_wall[3]);
  EXPECT_TRUE(bar.face_on_wall[2] && bar.face_on_wall[4] && bar.face_on_wall[5]);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<real> ux(0.031, 0.069), uy(0.001, 0.049), uz(0.0001, 0.2 - 0.0001);
  int near_z_wall = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    const Vec3 p{ux(rng), uy(rng), trial % 2 == 0 ? 0.0001 + 0.004 * uz(rng) : uz(rng)};
    // The way out: the nearest of the -x, +x and +y faces (the others lie on the floor and the z walls).
    const real gaps[3] = {p.x - bar.lo.x, bar.hi.x - p.x, bar.hi.y - p.y};
    const Vec3 normals[3] = {{-1, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    int best = 0;
    for (int k = 1; k < 3; ++k)
      if (gaps[k] < gaps[best]) best = k;
    const BodyContact c = bar.closest(p);
    ASSERT_EQ(c.distance, -gaps[best]) << p.x << " " << p.y << " " << p.z;
    ASSERT_EQ(c.normal.x, normals[best].x);
    ASSERT_EQ(c.normal.y, normals[best].y);
    ASSERT_EQ(c.normal.z, 0.0);
    if (p.z < gaps[best] && p.z < p.y - bar.lo.y) {
      ++near_z_wall;
      EXPECT_EQ(unmarked.closest(p).normal.z, -1.0) << "without the marks the -z face, on the wall, was the way out";
    }
  }
  EXPECT_GT(near_z_wall, 1000);
}
