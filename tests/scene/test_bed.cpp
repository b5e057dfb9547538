// Bed preparation: random insertion (overlaps, bounds, determinism, distributions) and CSV beds.
#include "scene/bed.hpp"
#include "scene_test_util.hpp"

#include <chrono>
#include <cmath>
#include <algorithm>
#include <cstdio>
#include <vector>

namespace granmix::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

//! Brute force over all pairs: the smallest gap ratio |xi - xj| / (ri + rj).
double min_separation_ratio(const HostParticles& p) {
  double worst = 1e300;
  for (int i = 0; i < p.size(); ++i)
    for (int j = i + 1; j < p.size(); ++j) {
      double d2 = 0;
      for (int a = 0; a < 3; ++a) d2 += (p.x(i, a) - p.x(j, a)) * (p.x(i, a) - p.x(j, a));
      worst = std::min(worst, std::sqrt(d2) / (p.radius(i) + p.radius(j)));
    }
  return worst;
}

//! Every sphere inside the footprint of the box along a and b, above the floor along up.
void expect_inside_footprint(const Scene& s, const HostParticles& p) {
  const UpAxis up = up_axis(s.gravity);
  int outside = 0;
  for (int i = 0; i < p.size(); ++i) {
    const double r = p.radius(i);
    for (int a = 0; a < 3; ++a) {
      const double x = p.x(i, a);
      if (a != up.axis) {
        outside += x - r < s.domain.min[a] || x + r > s.domain.max[a];
      } else if (up.sign > 0) {
        outside += x - r < s.domain.min[a];
      } else {
        outside += x + r > s.domain.max[a];
      }
    }
  }
  EXPECT_EQ(outside, 0);
}

bool same_bed(const HostParticles& a, const HostParticles& b) {
  if (a.size() != b.size()) return false;
  for (int i = 0; i < a.size(); ++i) {
    if (a.radius(i) != b.radius(i) || a.gid(i) != b.gid(i)) return false;
    for (int d = 0; d < 3; ++d)
      if (a.x(i, d) != b.x(i, d)) return false;
  }
  return true;
}

TEST(Bed, PaperSceneInsertion) {
  const Scene s = default_scene();
  const PreparedBed bed = make_initial_bed(s);
  const HostParticles& p = bed.particles;
  ASSERT_EQ(p.size(), 1600);
  EXPECT_GE(min_separation_ratio(p), 1.01 * (1 - 1e-12)) << "overlap or no insertion gap";
  expect_inside_footprint(s, p);
  // Clear of the bar at rest.
  const auto& b = *s.stirrer;
  int in_bar = 0;
  for (int i = 0; i < p.size(); ++i) {
    const double qx = std::clamp(p.x(i, 0), b.start[0], b.start[0] + b.size[0]);
    const double qy = std::clamp(p.x(i, 1), b.start[1], b.start[1] + b.size[1]);
    in_bar += std::hypot(p.x(i, 0) - qx, p.x(i, 1) - qy) < p.radius(i);
  }
  EXPECT_EQ(in_bar, 0);
  // 1600 particles do not fit the box loosely: a column above it, but the box is used first.
  EXPECT_GT(bed.extent.height, 0.4);
  int in_box = 0;
  for (int i = 0; i < p.size(); ++i) in_box += p.x(i, 1) + p.radius(i) <= 0.4;
  EXPECT_GT(in_box, 400);
  std::printf("paper bed: %d of %d particles inside the box, bed reaches y = %.3f m\n", in_box, p.size(),
              bed.extent.height);
  double top = 0;
  for (int i = 0; i < p.size(); ++i) top = std::max(top, p.x(i, 1) + p.radius(i));
  EXPECT_EQ(bed.extent.height, top);
  EXPECT_EQ(bed.extent.vmax, 0.0);
  // State: gid in order, at rest, solid spheres of the material's density, zero history.
  for (int i = 0; i < p.size(); ++i) {
    ASSERT_EQ(p.gid(i), i);
    const double r = p.radius(i);
    ASSERT_GE(r, 0.005);
    ASSERT_LE(r, 0.015);
    ASSERT_NEAR(p.mass(i), 700 * 4.0 / 3.0 * kPi * r * r * r, 1e-15);
    ASSERT_NEAR(p.inertia(i), 0.4 * p.mass(i) * r * r, 1e-18);
    for (int d = 0; d < 3; ++d) {
      ASSERT_EQ(p.v(i, d), 0.0);
      ASSERT_EQ(p.w(i, d), 0.0);
      ASSERT_EQ(p.d2x(i, d), 0.0);
      for (int k = 0; k < kWallSlots; ++k) ASSERT_EQ(p.wall_history(i, k, d), 0.0);
    }
  }
  EXPECT_EQ(bed.extent.rmin, *std::min_element(p.radius.data(), p.radius.data() + p.size()));
  EXPECT_EQ(bed.extent.rmax, *std::max_element(p.radius.data(), p.radius.data() + p.size()));
}

TEST(Bed, SizesStayMixedAlongTheHeight) {
  // Insertion order is the draw order, so the column is not sorted by size: the mean radius
  // of the lower and the upper half of the bed agree.
  const HostParticles p = make_initial_bed(default_scene()).particles;
  std::vector<std::pair<double, double>> by_height;
  for (int i = 0; i < p.size(); ++i) by_height.emplace_back(p.x(i, 1), p.radius(i));
  std::sort(by_height.begin(), by_height.end());
  double lower = 0, upper = 0;
  const std::size_t half = by_height.size() / 2;
  for (std::size_t i = 0; i < by_height.size(); ++i) (i < half ? lower : upper) += by_height[i].second;
  EXPECT_NEAR(lower / half, upper / (by_height.size() - half), 0.0008);
}

TEST(Bed, RadiusRatioTen) {
  const Scene s = default_scene({"particles.radius_min=0.001", "particles.radius_max=0.01", "particles.count=3000"});
  const HostParticles p = make_initial_bed(s).particles;
  ASSERT_EQ(p.size(), 3000);
  EXPECT_GE(min_separation_ratio(p), 1.01 * (1 - 1e-12));
  expect_inside_footprint(s, p);
}

TEST(Bed, ColumnFollowsGravity) {
  // Gravity along +x: "up" is -x, the column grows below x = min.
  const Scene s = default_scene({"physics.gravity=[10,0,0]", "domain.walls=[\"x+\"]", "stirrer.stroke=0"});
  const UpAxis up = up_axis(s.gravity);
  EXPECT_EQ(up.axis, 0);
  EXPECT_EQ(up.sign, -1);
  const PreparedBed bed = make_initial_bed(s);
  expect_inside_footprint(s, bed.particles);
  EXPECT_GE(min_separation_ratio(bed.particles), 1.01 * (1 - 1e-12));
  double lowest = 1;
  for (int i = 0; i < bed.particles.size(); ++i)
    lowest = std::min(lowest, bed.particles.x(i, 0) - bed.particles.radius(i));
  EXPECT_LT(lowest, 0.0) << "the paper bed does not fit a 0.2 m deep box either way";
  EXPECT_DOUBLE_EQ(bed.extent.height, 0.2 - lowest);
}

TEST(Bed, UpAxis) {
  EXPECT_EQ(up_axis({0, -10, 0}).axis, 1);
  EXPECT_EQ(up_axis({0, -10, 0}).sign, 1);
  EXPECT_EQ(up_axis({0, 0, 9.81}).axis, 2);
  EXPECT_EQ(up_axis({0, 0, 9.81}).sign, -1);
  EXPECT_EQ(up_axis({1, -3, 2}).axis, 1);
  EXPECT_EQ(up_axis({0, 0, 0}).axis, 1) << "no gravity: +y";
  EXPECT_EQ(up_axis({0, 0, 0}).sign, 1);
}

TEST(Bed, DeterministicPerSeed) {
  const HostParticles a = make_initial_bed(default_scene()).particles;
  const HostParticles b = make_initial_bed(default_scene()).particles;
  const HostParticles c = make_initial_bed(default_scene({"particles.seed=2"})).particles;
  EXPECT_TRUE(same_bed(a, b));
  EXPECT_FALSE(same_bed(a, c));
  int same_radius = 0;
  for (int i = 0; i < a.size(); ++i) same_radius += a.radius(i) == c.radius(i);
  EXPECT_LT(same_radius, 5);
}

TEST(Bed, RadiiAreCompilerIndependent) {
  // mt19937_64's output is fixed by the C++ standard and the mapping to [0, 1) is ours, so
  // these values hold for every conforming library (std::uniform_real_distribution's do not).
  std::mt19937_64 rng(1);
  const std::uint64_t first = rng();
  EXPECT_EQ(first, 2469588189546311528ull);
  std::mt19937_64 again(1);
  EXPECT_EQ(uniform01(again), static_cast<double>(first >> 11) / 9007199254740992.0);
  ParticlesSpec spec;
  spec.count = 3;
  spec.radius_min = 0.005;
  spec.radius_max = 0.015;
  std::mt19937_64 r3(1);
  const auto radii = draw_radii(spec, r3);
  std::mt19937_64 ref(1);
  for (const double r : radii) EXPECT_EQ(r, 0.005 + (0.015 - 0.005) * (static_cast<double>(ref() >> 11) * 0x1.0p-53));
}

TEST(Bed, Distributions) {
  ParticlesSpec spec;
  spec.count = 20000;
  spec.radius_min = 0.005;
  spec.radius_max = 0.015;
  std::mt19937_64 rng(3);
  auto uniform = draw_radii(spec, rng);
  double mean = 0, mean3 = 0;
  for (double r : uniform) {
    ASSERT_GE(r, spec.radius_min);
    ASSERT_LE(r, spec.radius_max);
    mean += r / spec.count;
  }
  EXPECT_NEAR(mean, 0.01, 1e-4);  // sd of the mean: 0.01 / sqrt(12 * 20000) = 2e-5
  spec.distribution = Distribution::uniform_volume;
  auto volume = draw_radii(spec, rng);
  for (double r : volume) {
    ASSERT_GE(r, spec.radius_min);
    ASSERT_LE(r, spec.radius_max);
    mean3 += r * r * r / spec.count;
  }
  EXPECT_NEAR(mean3, 0.5 * (0.005 * 0.005 * 0.005 + 0.015 * 0.015 * 0.015), 2e-8);
  // Equal radii are allowed.
  spec.radius_min = spec.radius_max;
  for (double r : draw_radii(spec, rng)) ASSERT_EQ(r, spec.radius_max);
}

TEST(Bed, ClosedBoxThatIsTooSmall) {
  const std::string msg = expect_input_error(
      [] { make_initial_bed(default_scene({"domain.walls=[\"x-\",\"x+\",\"y-\",\"y+\",\"z-\",\"z+\"]"})); },
      "particles.count");
  EXPECT_NE(msg.find("top wall"), std::string::npos) << msg;
  // A closed box that is big enough is fine.
  const Scene roomy =
      default_scene({"domain.walls=[\"x-\",\"x+\",\"y-\",\"y+\",\"z-\",\"z+\"]", "particles.count=200"});
  const PreparedBed bed = make_initial_bed(roomy);
  EXPECT_EQ(bed.extent.height, 0.4);
  for (int i = 0; i < bed.particles.size(); ++i) ASSERT_LE(bed.particles.x(i, 1) + bed.particles.radius(i), 0.4);
}

TEST(Bed, FootprintTooNarrowForTheClearance) {
  // 2 r < extent passes validation, 2 r (1 + gap) does not fit.
  expect_input_error(
      [] {
        make_initial_bed(default_scene({"particles.radius_min=0.0995", "particles.radius_max=0.0995",
                                        "particles.count=1", "stirrer.size=[0.01,0.01]", "stirrer.start=[0,0]"}));
      },
      "particles.radius_max");
}

TEST(Bed, TwentyThousandParticlesAreQuick) {
  const Scene s = default_scene({"particles.count=20000", "particles.radius_min=0.002", "particles.radius_max=0.006"});
  const auto t0 = std::chrono::steady_clock::now();
  const PreparedBed bed = make_initial_bed(s);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("20000 particles inserted in %.3f s, bed height %.3f m\n", seconds, bed.extent.height);
  EXPECT_EQ(bed.particles.size(), 20000);
  EXPECT_LT(seconds, 3.0);  // well under a second in a Release build; loose for sanitizer builds
}

// ---------------------------------------------------------------- CSV beds

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = scratch(name);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  std::fputs(text.c_str(), f);
  std::fclose(f);
  return path;
}

Scene csv_scene(const std::string& path) { return default_scene({"particles.file=\"" + path + "\""}); }

TEST(BedCsv, WriteThenReadGivesTheSameBed) {
  const Scene s = default_scene({"particles.count=400"});  // fits the box: no particle in the column
  PreparedBed bed = make_initial_bed(s);
  // Non-zero velocities and awkward values, in a storage order that is not gid order.
  HostParticles& p = bed.particles;
  for (int i = 0; i < p.size(); ++i) {
    p.v(i, 0) = 0.1 * i / 3.0;
    p.w(i, 2) = -1.0 / (i + 1);
  }
  std::swap(p.gid(0), p.gid(1));
  const std::string path = scratch("roundtrip.csv");
  write_bed_csv(path, p);
  const PreparedBed back = make_initial_bed(csv_scene(path));
  EXPECT_EQ(bed.extent.height, 0.4);
  ASSERT_EQ(back.particles.size(), p.size());
  // Rows are in gid order: row 0 is the particle whose gid is 0 (storage row 1).
  for (int i = 0; i < p.size(); ++i) {
    const int src = i == 0 ? 1 : (i == 1 ? 0 : i);
    ASSERT_EQ(back.particles.gid(i), i);
    ASSERT_EQ(back.particles.radius(i), p.radius(src));
    for (int d = 0; d < 3; ++d) {
      ASSERT_EQ(back.particles.x(i, d), p.x(src, d));
      ASSERT_EQ(back.particles.v(i, d), p.v(src, d));
      ASSERT_EQ(back.particles.w(i, d), p.w(src, d));
    }
    ASSERT_EQ(back.particles.mass(i), p.mass(src));
  }
  EXPECT_EQ(back.extent.vmax, 0.1 * (p.size() - 1) / 3.0);
}

TEST(BedCsv, ColumnsInAnyOrderAndBlankLines) {
  const std::string path =
      write_file("order.csv", "r, z,y,x ,wz,wy,wx,vz,vy,vx\r\n\n0.01,0.05,0.2,0.15,0,0,3,0,-1,2\r\n\n");
  const HostParticles p = make_initial_bed(csv_scene(path)).particles;
  ASSERT_EQ(p.size(), 1);
  EXPECT_EQ(p.x(0, 0), 0.15);
  EXPECT_EQ(p.x(0, 1), 0.2);
  EXPECT_EQ(p.x(0, 2), 0.05);
  EXPECT_EQ(p.v(0, 0), 2.0);
  EXPECT_EQ(p.v(0, 1), -1.0);
  EXPECT_EQ(p.w(0, 0), 3.0);
  EXPECT_EQ(p.radius(0), 0.01);
}

TEST(BedCsv, MalformedFiles) {
  const std::string header = "x,y,z,vx,vy,vz,wx,wy,wz,r\n";
  const std::string good = "0.1,0.2,0.1,0,0,0,0,0,0,0.01\n";
  struct Case {
    const char* name;
    std::string text;
    const char* expect;  // part of the message
  };
  const std::vector<Case> cases = {
      {"empty.csv", "", "empty file"},
      {"header_only.csv", header, "no particles"},
      {"missing_col.csv", "x,y,z,vx,vy,vz,wx,wy,wz\n" + good, "line 1: missing column 'r'"},
      {"unknown_col.csv", "x,y,z,vx,vy,vz,wx,wy,wz,r,q\n", "line 1: unknown column 'q'"},
      {"dup_col.csv", "x,y,z,vx,vy,vz,wx,wy,wz,r,x\n", "line 1: column 'x' appears twice"},
      {"short_row.csv", header + good + "0.1,0.2,0.1,0,0,0,0,0,0\n", "line 3: expected 10 values, found 9"},
      {"long_row.csv", header + "0.1,0.2,0.1,0,0,0,0,0,0,0.01,5\n", "line 2: expected 10 values, found 11"},
      {"text_value.csv", header + "0.1,abc,0.1,0,0,0,0,0,0,0.01\n", "line 2: column y: 'abc'"},
      {"partial_number.csv", header + "0.1,0.2x,0.1,0,0,0,0,0,0,0.01\n", "line 2: column y: '0.2x'"},
      {"empty_value.csv", header + "0.1,,0.1,0,0,0,0,0,0,0.01\n", "line 2: column y: ''"},
      {"nan_value.csv", header + "0.1,0.2,0.1,nan,0,0,0,0,0,0.01\n", "line 2: column vx: 'nan'"},
      {"zero_radius.csv", header + good + good + "0.1,0.2,0.1,0,0,0,0,0,0,0\n", "line 4: radius r = 0.0 must be > 0"},
      {"negative_radius.csv", header + "0.1,0.2,0.1,0,0,0,0,0,0,-0.01\n", "line 2: radius r = -0.01"},
      {"outside.csv", header + "0.1,0.5,0.1,0,0,0,0,0,0,0.01\n", "line 2: centre y = 0.5 is outside the domain"},
      {"outside_low.csv", header + "-0.1,0.2,0.1,0,0,0,0,0,0,0.01\n", "line 2: centre x = -0.1 is outside"},
      {"in_bar.csv", header + "0.05,0.02,0.1,0,0,0,0,0,0,0.01\n", "line 2: the centre lies inside the stirrer bar"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string path = write_file(c.name, c.text);
    const std::string msg = expect_input_error([&] { make_initial_bed(csv_scene(path)); }, "particles.file");
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.expect), std::string::npos) << msg;
  }
  const std::string missing =
      expect_input_error([] { make_initial_bed(csv_scene(scratch("nope.csv"))); }, "particles.file");
  EXPECT_NE(missing.find("cannot open"), std::string::npos) << missing;
}

TEST(BedCsv, ImpactScene) {
  const PreparedBed bed = make_initial_bed(load_scene_file(scenes_dir() + "/impact.toml"));
  ASSERT_EQ(bed.particles.size(), 2);
  EXPECT_EQ(bed.particles.v(0, 0), 0.5);
  EXPECT_EQ(bed.particles.v(1, 0), -0.5);
  EXPECT_EQ(bed.extent.vmax, 0.5);
  EXPECT_EQ(bed.extent.rmin, 0.01);
}

TEST(Bed, PourScene) {
  const Scene s = load_scene_file(scenes_dir() + "/pour.toml");
  const PreparedBed bed = make_initial_bed(s);
  EXPECT_EQ(bed.particles.size(), 300);
  EXPECT_GE(min_separation_ratio(bed.particles), 1.01 * (1 - 1e-12));
  expect_inside_footprint(s, bed.particles);
  EXPECT_EQ(bed.extent.height, 0.2) << "300 particles fit the box loosely: no column";
}

}  // namespace
}  // namespace granmix::test
