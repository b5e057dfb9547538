// Settling: the paper box with 400 particles after settling (in-process, Serial), and the
// stop rule on a single resting sphere.
#include "app_test_support.hpp"

#include <analysis/segregation.hpp>
#include <driver/observables.hpp>
#include <driver/run_job.hpp>
#include <io/snapshot.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>

namespace granmix::apptest {
namespace {

//! The paper scene with 400 particles, settled once for all tests of the suite until the
//! settle rule finds it at rest, within at most 5 s (measured: at rest at t = 3.59 s, about
//! 22 s on one core). Particles land by about 0.5 s (they are inserted up to 0.25 m); with the
//! paper's weak damping (restitution about 0.97) the bed then needs 2 to 3 s more to come to
//! rest, how long depends on the last rattlers (a 2.5 s settle once left one at 7 cm/s). A
//! few particles may keep rolling or spinning on the spot: the model has no rolling or
//! twisting resistance, so such motion is not damped.
class PaperBox400 : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string dir = std::string(GRANMIX_APP_SCRATCH) + "/PaperBox400";
    std::filesystem::create_directories(dir);
    RunOptions o;
    o.overrides = {"particles.count=400", "time.settle=5"};
    o.settle_only = true;
    o.output_file = dir + "/bed.h5";
    scene_ = std::make_unique<Scene>(resolve_scene(o));
    RunJob<Kokkos::Serial> job(*scene_, o);
    job.start();
    bed_ = std::make_unique<Snapshot>(make_snapshot(0, job.simulation().host_state()));
    energies_ = bed_energies(job.simulation().host_state());
    overlap_ = job.simulation().max_overlap_ratio();
    at_rest_ = job.settle_result().at_rest;
    job.finish();
  }
  static void TearDownTestSuite() {
    bed_.reset();
    scene_.reset();
  }
  static std::unique_ptr<Scene> scene_;
  static std::unique_ptr<Snapshot> bed_;
  static BedEnergies energies_;
  static double overlap_;
  static bool at_rest_;
};
std::unique_ptr<Scene> PaperBox400::scene_;
std::unique_ptr<Snapshot> PaperBox400::bed_;
BedEnergies PaperBox400::energies_;
double PaperBox400::overlap_ = 0;
bool PaperBox400::at_rest_ = false;

TEST_F(PaperBox400, NoParticleOutsideTheBoxOrInTheBar) {
  const DomainSpec& d = scene_->domain;
  const StirrerSpec& bar = *scene_->stirrer;
  ASSERT_EQ(bed_->size(), 400u);
  for (std::size_t i = 0; i < bed_->size(); ++i) {
    const double* x = &bed_->x[3 * i];
    const double r = bed_->r[i], slack = 0.01 * r;  // walls may be touched with a small overlap
    for (int a = 0; a < 3; ++a) {
      EXPECT_GE(x[a] - r, d.min[a] - slack) << "particle " << i << " axis " << a;
      EXPECT_LE(x[a] + r, d.max[a] + slack) << "particle " << i << " axis " << a;  // the open top too: the bed is low
    }
    // Distance from the bar's cross-section (it spans z fully).
    const double dx = std::max({bar.start[0] - x[0], 0.0, x[0] - bar.start[0] - bar.size[0]});
    const double dy = std::max({bar.start[1] - x[1], 0.0, x[1] - bar.start[1] - bar.size[1]});
    EXPECT_GE(std::hypot(dx, dy), r - slack) << "particle " << i << " overlaps the bar";
  }
}

TEST_F(PaperBox400, BedIsAtRest) {
  // The bed as a whole: rms speed below 1 mm/s (the speed gained in a free fall of 50 nm).
  // Single particles may still roll or spin on the spot (no rolling resistance in the
  // model), so the largest speed gets a looser bound, 3 cm/s.
  EXPECT_TRUE(at_rest_) << "the settle rule did not find the bed at rest within 5 s";
  const double rms = std::sqrt(2 * energies_.kinetic / energies_.mass);
  EXPECT_LT(rms, 1e-3);
  EXPECT_LT(energies_.max_speed, 0.03);
}

TEST_F(PaperBox400, OverlapsAreSmall) {
  // Static load: a bottom particle carries about phi rho g H pi r^2 = 0.13 N; Hooke gives
  // h / r ~ 2e-4. Anything near 1% means impacts, not a resting bed.
  EXPECT_LT(overlap_, 0.01);
}

TEST_F(PaperBox400, HeightMatchesThePackingFraction) {
  // Estimate: H = (V / phi + V_bar) / A. V: the particles' volume; A: the 0.2 m x 0.2 m
  // footprint; phi = 0.60: random packings of frictional spheres lie between loose (about
  // 0.55 at mu = 0.5) and close (0.64); the radius spread (5 to 15 mm) raises phi a little,
  // walls only 7 largest diameters apart lower it. The bar (0.04 x 0.05 m, full z width) is
  // submerged (H > 0.05 m), so its volume is added. For these 400 radii H = 0.0965 m.
  double volume = 0;
  for (double r : bed_->r) volume += 4.0 / 3.0 * M_PI * r * r * r;
  const DomainSpec& d = scene_->domain;
  const StirrerSpec& bar = *scene_->stirrer;
  const double area = (d.max[0] - d.min[0]) * (d.max[2] - d.min[2]);
  const double bar_volume = bar.size[0] * bar.size[1] * (d.max[2] - d.min[2]);
  const double estimate = (volume / 0.60 + bar_volume) / area;
  ASSERT_GT(estimate, bar.start[1] + bar.size[1]);

  analysis::BedFootprint columns;  // H_PB, as the analysis module defines it
  columns.up_axis = 1;
  columns.floor = d.min[1];
  columns.lo = {d.min[0], d.min[2]};
  columns.hi = {d.max[0], d.max[2]};
  columns.column = (d.max[0] - d.min[0]) / 7;  // 7 x 7 columns just under one largest diameter, none empty
  const double height = analysis::bed_height(bed_->x, bed_->r, columns);
  EXPECT_NEAR(height, estimate, 0.1 * estimate) << "estimate " << estimate;
}

//! One sphere placed on the floor of a small box.
std::string one_sphere_scene(const std::string& dir, const std::string& gravity, double settle) {
  write_text(dir + "/one.csv", "x,y,z,vx,vy,vz,wx,wy,wz,r\n0.05,0.01,0.05,0,0,0,0,0,0,0.01\n");
  write_text(dir + "/one.toml", R"([domain]
min = [0.0, 0.0, 0.0]
max = [0.1, 0.1, 0.1]
[particles]
file = "one.csv"
[material]
density = 700.0
youngs_modulus = 1e7
poisson_ratio = 0.2
shear_modulus = 3e6
damping_normal = 100.0
damping_tangential = 100.0
friction = 0.5
[time]
dt = 1e-5
duration = 0.01
settle = )" + std::to_string(settle) +
                                    R"(
[physics]
gravity = )" + gravity + R"(
[output]
file = "one.h5"
)");
  return dir + "/one.toml";
}

TEST(SettleRule, StopsWhenTheBedIsAtRest) {
  // The sphere rests on the floor (it only sinks to its static overlap, 3.5e-5 m): the rule
  // stops at its first chance, two checks (0.02 s) in, not after the 1 s settle time.
  const std::string dir = scratch_dir();
  RunOptions o;
  o.scene_file = one_sphere_scene(dir, "[0.0, -10.0, 0.0]", 1.0);
  o.settle_only = true;
  o.output_file = dir + "/one.h5";
  RunJob<Kokkos::Serial> job(resolve_scene(o), o);
  job.start();
  const SettleResult& s = job.settle_result();
  EXPECT_TRUE(s.at_rest);
  EXPECT_EQ(s.steps, 2000);
  EXPECT_LT(s.energy, s.threshold);
  const double m = 700 * 4.0 / 3.0 * M_PI * 1e-6;
  EXPECT_DOUBLE_EQ(s.threshold, 1e-6 * m * 10 * 0.01);
  EXPECT_EQ(job.simulation().time(), 0.0);  // the clock restarts after settling
  EXPECT_TRUE(job.simulation().bar_moving());
  job.finish();
}

TEST(SettleRule, WithoutGravityRunsTheFullSettleTime) {
  const std::string dir = scratch_dir();
  RunOptions o;
  o.scene_file = one_sphere_scene(dir, "[0.0, 0.0, 0.0]", 0.05);
  o.settle_only = true;
  o.output_file = dir + "/one.h5";
  RunJob<Kokkos::Serial> job(resolve_scene(o), o);
  job.start();
  EXPECT_FALSE(job.settle_result().at_rest);
  EXPECT_EQ(job.settle_result().steps, 5000);
  job.finish();
}

}  // namespace
}  // namespace granmix::apptest
