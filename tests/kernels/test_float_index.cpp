// Double-to-integer conversions at the edges of the doubles (+-1e300, +-inf, NaN, the int
// range), and the cell binning of particles that have flown off to such coordinates.
#include <granmix/float_index.hpp>
#include <granmix/walls.hpp>
#include <kernels/bin_particles.hpp>

#include "backend.hpp"
#include "helpers.hpp"

#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <limits>
#include <vector>

using namespace granmix;
using namespace granmix::test;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
//! Values whose conversion to int is undefined behaviour, and their neighbours inside the range.
const std::vector<double> kEdges = {-1e300,        1e300,  -kInf,   kInf,         kNaN, -kNaN, 2147483648.0,
                                    -2147483649.0, 9.3e18, -9.3e18, 4294967295.5, -0.0, 0.0};
}  // namespace

TEST(FloatIndex, ClampedCellIsFloorInsideAndTheBorderOutside) {
  const int n = 7;
  EXPECT_EQ(clamped_cell(0.0, n), 0);
  EXPECT_EQ(clamped_cell(-0.0, n), 0);
  EXPECT_EQ(clamped_cell(0.999, n), 0);
  EXPECT_EQ(clamped_cell(3.5, n), 3);
  EXPECT_EQ(clamped_cell(6.999999, n), 6);
  EXPECT_EQ(clamped_cell(7.0, n), 6);
  EXPECT_EQ(clamped_cell(-0.5, n), 0);
  EXPECT_EQ(clamped_cell(-1e300, n), 0);
  EXPECT_EQ(clamped_cell(1e300, n), n - 1);
  EXPECT_EQ(clamped_cell(-kInf, n), 0);
  EXPECT_EQ(clamped_cell(kInf, n), n - 1);
  EXPECT_EQ(clamped_cell(kNaN, n), 0);
  EXPECT_EQ(clamped_cell(2147483648.0, n), n - 1);
  EXPECT_EQ(clamped_cell(-2147483649.0, n), 0);
  EXPECT_EQ(clamped_cell(1e300, 1), 0);
  EXPECT_EQ(clamped_cell(2147483646.5, INT_MAX), 2147483646);
  for (const double c : kEdges) {
    const int k = clamped_cell(c, n);
    EXPECT_GE(k, 0) << c;
    EXPECT_LT(k, n) << c;
  }
}

TEST(FloatIndex, ClampedCountTruncatesIntoItsRange) {
  EXPECT_EQ(clamped_count(5.9, 1, 512), 5);
  EXPECT_EQ(clamped_count(0.3, 1, 512), 1);
  EXPECT_EQ(clamped_count(600.0, 1, 512), 512);
  EXPECT_EQ(clamped_count(1e300, 1, 512), 512);
  EXPECT_EQ(clamped_count(kInf, 1, 512), 512);
  EXPECT_EQ(clamped_count(-kInf, 1, 512), 1);
  EXPECT_EQ(clamped_count(kNaN, 1, 512), 1);
  EXPECT_EQ(clamped_count(-1e300, 0, INT_MAX), 0);
  EXPECT_EQ(clamped_count(1e300, 0, INT_MAX), INT_MAX);
  EXPECT_EQ(clamped_count(2147483646.9, 0, INT_MAX), 2147483646);
  for (const double x : kEdges) {
    const int k = clamped_count(x, 1, 512);
    EXPECT_GE(k, 1) << x;
    EXPECT_LE(k, 512) << x;
  }
}

TEST(FloatIndex, ClampedRoundRoundsLikeLlroundInsideItsRange) {
  const std::int64_t hi = std::int64_t(1) << 53;
  for (const double x : {1.0, 1.49999, 1.5, 2.5, 99999.5, 12345678.25, 4.0e15 + 0.5})
    EXPECT_EQ(clamped_round(x, 1, hi), std::llround(x)) << x;
  EXPECT_EQ(clamped_round(0.2, 1, hi), 1);
  EXPECT_EQ(clamped_round(-1e300, 1, hi), 1);
  EXPECT_EQ(clamped_round(-kInf, 1, hi), 1);
  EXPECT_EQ(clamped_round(kNaN, 1, hi), 1);
  EXPECT_EQ(clamped_round(1e300, 1, hi), hi);
  EXPECT_EQ(clamped_round(kInf, 1, hi), hi);
  for (const double x : kEdges) {
    const std::int64_t k = clamped_round(x, 1, hi);
    EXPECT_GE(k, 1) << x;
    EXPECT_LE(k, hi) << x;
  }
}

TEST(FloatIndex, CellGridPutsFarAwayAndNonFiniteCoordinatesInBorderCells) {
  const CellGrid g = CellGrid::covering({0, 0, 0}, {0.2, 0.4, 0.2}, 0.031);
  ASSERT_EQ(g.nx, 7);  // ceil(0.2 / 0.031): cells of the cutoff, the last one past the wall
  ASSERT_EQ(g.ny, 13);
  for (const double c : kEdges) {
    for (int axis = 0; axis < 3; ++axis) {
      Vec3 p{0.1, 0.2, 0.1};
      (axis == 0 ? p.x : axis == 1 ? p.y : p.z) = c;
      int cx, cy, cz;
      g.cell_of(p, cx, cy, cz);
      const int flat = g.flat(cx, cy, cz);
      EXPECT_GE(flat, 0) << c << " on axis " << axis;
      EXPECT_LT(flat, g.num_cells()) << c << " on axis " << axis;
      const int k = axis == 0 ? cx : axis == 1 ? cy : cz;
      const int n = axis == 0 ? g.nx : axis == 1 ? g.ny : g.nz;
      EXPECT_EQ(k, c > 0 ? n - 1 : 0) << c << " on axis " << axis;  // NaN: the lower border
    }
  }
  // A grid over a non-finite or absurd span still has at least 1 cell per axis and at most the
  // cap in all.
  for (const double c : {kInf, kNaN, 1e300}) {
    for (const double d : {0.4, c}) {
      const CellGrid h = CellGrid::covering({0, 0, 0}, {c, d, -c}, 0.031, 100000);
      EXPECT_GE(h.nx, 1);
      EXPECT_GE(h.ny, 1);
      EXPECT_GE(h.nz, 1);
      EXPECT_LE(static_cast<std::int64_t>(h.nx) * h.ny * h.nz, 100000) << c << " " << d;
    }
  }
}

TEST(FloatIndex, BinningCountsEveryParticleWhereverItIs) {
  on_backend([](auto space) {
    using mem = typename decltype(space)::memory_space;
    std::vector<Ball> balls;
    for (const double c : kEdges)
      for (int axis = 0; axis < 3; ++axis) {
        Ball b;
        b.r = 0.01;
        b.x = {0.1, 0.2, 0.1};
        (axis == 0 ? b.x.x : axis == 1 ? b.x.y : b.x.z) = c;
        b.v = b.w = {0, 0, 0};
        balls.push_back(b);
      }
    const HostParticles h = make_store(balls, 700);
    const ParticleStore<mem> s = copy_store<mem>(h);
    const CellGrid grid = CellGrid::covering({0, 0, 0}, {0.2, 0.4, 0.2}, 0.031);
    CellList<mem> cells;
    bin_particles(space, cells, grid, s.x, s.size());
    auto start = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), cells.cell_start);
    auto cell_of = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), cells.cell_of);
    EXPECT_EQ(start(grid.num_cells()), h.size());
    for (int i = 0; i < h.size(); ++i) {
      EXPECT_GE(cell_of(i), 0);
      EXPECT_LT(cell_of(i), grid.num_cells());
    }
  });
}

TEST(FloatIndex, BarOfAnAbsurdPeriodStaysAtItsStart) {
  BarMotion m;
  m.size = {0.04, 0.05, 0.2};
  m.origin = {0.03, 0, 0};
  m.stroke = 0.1;
  for (const double period : {1e-308, 1e-300, 5e-324}) {
    m.period = period;
    const BarState s = m.at(1.0, true);
    EXPECT_TRUE(std::isfinite(s.lo.x)) << period;
    EXPECT_GE(s.lo.x, m.origin.x);
    EXPECT_LE(s.lo.x, m.origin.x + m.stroke);
  }
  m.period = 20;
  EXPECT_DOUBLE_EQ(m.at(5.0, true).lo.x, 0.03 + 0.05);  // a quarter period: half the stroke
}
