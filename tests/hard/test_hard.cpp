// Hard cases of the engine, run through the granmix binary (child processes, like a user):
// stiff material, a fast impact, a radius ratio of 10, the paper's bar flush with the wall,
// a 20k-particle column, and a time step beyond the integrator's stability limit. Each case
// states what it checks. The bounds are physical estimates stated next to each check, not
// values read off a run.
//
// GRANMIX_HARD_REDUCED=1 (the sanitizer build, .ci/sanitize) shrinks the two expensive cases
// (the column: 2000 particles instead of 20000; the flush bar: half the bed); the checks stay.
#include "app_test_support.hpp"

#include <io/reader.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace granmix;
using namespace granmix::apptest;

namespace {

constexpr double kPi = 3.14159265358979323846;

bool reduced() {
  const char* e = std::getenv("GRANMIX_HARD_REDUCED");
  return e != nullptr && std::string(e) == "1";
}

//! "2" where the binary has OpenMP, "1" in a Serial-only build (which refuses --threads 2).
std::string two_threads_if_openmp() { return granmix_has_openmp() ? "2" : "1"; }

std::string num(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& sets) {
  for (const auto& s : sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  return args;
}

//! The paper's material (apps/scenes/paper.toml) and its Hooke contact, for the estimates.
struct Material {
  double density = 700, E = 1e7, nu = 0.2, G = 3e6, gamma_n = 100;
  double kn() const { return (4.0 / 3.0) * E / (2 * (1 - nu)); }
  double mass(double r) const { return density * (4.0 / 3.0) * kPi * r * r * r; }
  //! Undamped angular frequency of a Hooke contact (reduced radius and mass).
  double omega0(double r_eff, double m_eff) const { return std::sqrt(kn() * r_eff / m_eff); }
  //! Contact time of the damped Hooke oscillator (half a damped period).
  double hooke_tc(double r_eff, double m_eff) const {
    const double w0 = omega0(r_eff, m_eff);
    return kPi / std::sqrt(w0 * w0 - 0.25 * gamma_n * gamma_n);
  }
};

//! Every particle of every snapshot: the same ids 0..n-1, finite, inside the box's walls (the
//! open top: below `ceiling`), and outside the bar's box when `bar_x` gives its left face at
//! the snapshot's time. Returns the number of snapshots checked; failures name the snapshot.
struct BoxCheck {
  std::array<double, 3> lo{0, 0, 0}, hi{0.2, 0.4, 0.2};
  double ceiling = 1e9;  //!< for the open top (y)
  std::size_t particles = 0;
};
std::size_t check_every_snapshot(const std::string& path, const BoxCheck& box) {
  const std::size_t n = count_snapshots(path);
  for (std::size_t s = 0; s < n; ++s) {
    const Snapshot snap = read_snapshot(path, s);
    EXPECT_EQ(snap.size(), box.particles) << "snapshot " << s << ": a particle is missing";
    for (std::size_t i = 0; i < snap.size(); ++i) {
      EXPECT_EQ(snap.id[i], static_cast<std::int64_t>(i)) << "snapshot " << s;
      for (int a = 0; a < 3; ++a) {
        const double x = snap.x[3 * i + a];
        const double top = a == 1 ? box.ceiling : box.hi[a];
        if (!(std::isfinite(x) && x >= box.lo[a] && x <= top)) {
          ADD_FAILURE() << "snapshot " << s << " (t = " << snap.t << " s): particle " << snap.id[i] << " at "
                        << "xyz"[a] << " = " << x << ", outside [" << box.lo[a] << ", " << top << "]";
          return s;
        }
      }
    }
  }
  return n;
}

//! Largest overlap / reduced radius over all particle pairs of a snapshot, by brute force:
//! independent of the engine's neighbor search, so a contact it missed shows up here. Every
//! pair is considered; the particles are swept in order of x so that a pair further apart in
//! x than the largest sum of radii (which cannot overlap) is skipped, which keeps a 20000-particle
//! snapshot cheap without a cell grid of its own.
double brute_force_max_overlap(const Snapshot& snap) {
  const std::size_t n = snap.size();
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return snap.x[3 * a] < snap.x[3 * b]; });
  double rmax = 0;
  for (double r : snap.r) rmax = std::max(rmax, r);
  double worst = 0;
  for (std::size_t a = 0; a < n; ++a) {
    const std::size_t i = order[a];
    for (std::size_t b = a + 1; b < n; ++b) {
      const std::size_t j = order[b];
      if (snap.x[3 * j] - snap.x[3 * i] >= snap.r[i] + rmax) break;
      double d2 = 0;
      for (int k = 0; k < 3; ++k)
        d2 += (snap.x[3 * i + k] - snap.x[3 * j + k]) * (snap.x[3 * i + k] - snap.x[3 * j + k]);
      const double h = snap.r[i] + snap.r[j] - std::sqrt(d2);
      if (h > 0) worst = std::max(worst, h / (snap.r[i] * snap.r[j] / (snap.r[i] + snap.r[j])));
    }
  }
  return worst;
}

//! The brute-force largest overlap over every snapshot of a file.
double brute_force_max_overlap(const std::string& path) {
  double worst = 0;
  for (std::size_t s = 0; s < count_snapshots(path); ++s)
    worst = std::max(worst, brute_force_max_overlap(read_snapshot(path, s)));
  return worst;
}

double max_of(const std::vector<double>& v) {
  double m = -std::numeric_limits<double>::infinity();
  for (double x : v) m = std::max(m, x);
  return m;
}

//! Writes a CSV bed (header x,y,z,vx,vy,vz,wx,wy,wz,r).
void write_bed(const std::string& path, const std::vector<std::array<double, 7>>& rows /* x y z vx vy vz r */) {
  std::ostringstream s;
  s << "x,y,z,vx,vy,vz,wx,wy,wz,r\n";
  for (const auto& p : rows)
    s << num(p[0]) << "," << num(p[1]) << "," << num(p[2]) << "," << num(p[3]) << "," << num(p[4]) << "," << num(p[5])
      << ",0,0,0," << num(p[6]) << "\n";
  write_text(path, s.str());
}

const std::string kImpactScene = std::string(GRANMIX_SCENES_DIR) + "/impact.toml";

}  // namespace

// Stiff material: E = 1e9 Pa (100x the paper's, wall material follows), dt = "auto" (1/15 of
// the contact time, which shrinks 10x). A 150-particle bed falls for 0.1 s. Checks: the run
// ends normally without a time-step warning, the largest overlap (by brute force over all
// pairs of a snapshot at every row, not the engine's neighbor list) stays below 0.02 of the
// reduced radius, and the kinetic energy never exceeds what the fall can release.
//   Bound: after 0.1 s of fall a particle moves at most g t = 1 m/s, so two meet at <= 2 m/s;
//   a Hooke pair overlaps at most v_rel / (r_eff omega0) = 2 / 266 = 0.0075 (E = 1e9:
//   r_eff omega0 = 266 m/s for any radius); 0.02 leaves a factor 2.7 for multiple contacts.
//   Energy: E_k(t) <= E_k(0) + sum m g (y_i(0) - r_i), the potential energy above the floor.
TEST(Hard, StiffMaterialAutoDt) {
  const std::string dir = scratch_dir();
  const Result r =
      run_granmix(with({"run", "-q", "--threads", "1", "-o", "stiff.h5"},
                       {"particles.count=150", "material.youngs_modulus=1e9", "time.dt=auto", "time.settle=0",
                        "time.duration=0.1", "output.timeseries_interval=0.001", "output.snapshot_interval=0.001"}),
                  dir);
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  const std::string out = dir + "/stiff.h5";
  // A snapshot at every row (101, and one at the end where dt does not divide the duration),
  // the overlap by brute force over all pairs of each.
  EXPECT_GE(count_snapshots(out), 101u);
  EXPECT_LE(count_snapshots(out), 102u);
  const double worst = brute_force_max_overlap(out);
  std::printf("  stiff: largest overlap %g of the reduced radius (brute force)\n", worst);
  EXPECT_GT(worst, 0) << "no contact at all: the case checks nothing";
  EXPECT_LT(worst, 0.02);
  const Snapshot first = read_snapshot(out, 0);
  const Material m;
  double budget = 0;
  for (std::size_t i = 0; i < first.size(); ++i) {
    const double mass = m.mass(first.r[i]);
    double v2 = 0;
    for (int a = 0; a < 3; ++a) v2 += first.v[3 * i + a] * first.v[3 * i + a];
    budget += 0.5 * mass * v2 + mass * 10.0 * (first.x[3 * i + 1] - first.r[i]);
  }
  const auto ke = read_timeseries(out, "kinetic_energy"), ke_rot = read_timeseries(out, "rotational_energy");
  for (std::size_t k = 0; k < ke.size(); ++k) EXPECT_LE(ke[k] + ke_rot[k], budget) << "row " << k;
  BoxCheck box;
  box.particles = 150;
  check_every_snapshot(out, box);
}

// A 10 m/s head-on impact of two r = 0.01 m spheres (5 m/s each, no gravity), dt = "auto"
// (dt_safety 0.05). Checks: no guard trip (the peak overlap, 0.36 of the reduced radius, is
// below guard.max_overlap = 2 and 10 m/s below 10 x the characteristic speed), the
// coefficient of restitution is the analytic Hooke value e = exp(-gamma_n t_c / 2) within
// 0.2 %, and the peak overlap matches the analytic damped oscillator within 3 % (rows every
// step; the sampled peak is within 0.3 % of the true one at 20 steps per contact).
TEST(Hard, TenMetresPerSecondImpact) {
  const std::string dir = scratch_dir();
  const double r0 = 0.01, v = 5.0, gap = 1e-3;
  write_bed(dir + "/pair.csv", {{-r0 - gap / 2, 0, 0, v, 0, 0, r0}, {r0 + gap / 2, 0, 0, -v, 0, 0, r0}});
  const Result r =
      run_granmix(with({"run", kImpactScene, "-q", "--threads", "1", "-o", "impact.h5"},
                       {"particles.file=" + dir + "/pair.csv", "time.dt_safety=0.05", "time.duration=0.002",
                        "output.snapshot_interval=0.002", "analysis.window=[0.0,0.002]"}),
                  dir);
  ASSERT_EQ(r.rc, 0) << r.err;
  const Snapshot end = read_last_snapshot(dir + "/impact.h5");
  ASSERT_EQ(end.size(), 2u);
  const double separating = end.v[3] - end.v[0];  // v1x - v0x after the impact
  const Material m;
  const double r_eff = r0 / 2, m_eff = m.mass(r0) / 2;
  const double tc = m.hooke_tc(r_eff, m_eff);
  const double e_analytic = std::exp(-0.5 * m.gamma_n * tc);
  EXPECT_NEAR(separating / (2 * v), e_analytic, 0.002 * e_analytic) << "t_c = " << tc << " s";
  // Peak of h(t) = (v_rel / w_d) exp(-gamma t / 2) sin(w_d t), sampled finely.
  const double w0 = m.omega0(r_eff, m_eff), wd = std::sqrt(w0 * w0 - 0.25 * m.gamma_n * m.gamma_n);
  double peak = 0;
  for (int k = 0; k <= 100000; ++k) {
    const double t = tc * k / 100000.0;
    peak = std::max(peak, 2 * v / wd * std::exp(-0.5 * m.gamma_n * t) * std::sin(wd * t));
  }
  const double peak_ratio = peak / r_eff;
  EXPECT_NEAR(max_of(read_timeseries(dir + "/impact.h5", "max_overlap_ratio")), peak_ratio, 0.03 * peak_ratio);
}

// Radius ratio 10, part 1: a small sphere (r = 2 mm) dropped 0.5 mm onto a big one (r = 2 cm)
// resting on the floor, on one vertical line. Checks: the pair contact is found (cells sized
// by the largest radius; the small sphere would otherwise fall through the big one) in every
// snapshot: the centre distance never drops below 0.99 (r_s + r_b) (the impact at 0.1 m/s
// overlaps 4e-3 of r_eff), the small sphere never rises above its drop height (no energy
// gain), nothing leaves the box.
TEST(Hard, RadiusRatioTenSmallOnBig) {
  const std::string dir = scratch_dir();
  const double rb = 0.02, rs = 0.002, drop = 5e-4;
  write_bed(dir + "/stack.csv", {{0.1, rb, 0.1, 0, 0, 0, rb}, {0.1, 2 * rb + rs + drop, 0.1, 0, 0, 0, rs}});
  const Result r =
      run_granmix(with({"run", kImpactScene, "-q", "--threads", "1", "-o", "stack.h5"},
                       {"particles.file=" + dir + "/stack.csv", "domain.min=[0.0,0.0,0.0]", "domain.max=[0.2,0.4,0.2]",
                        "domain.walls=[\"x-\",\"x+\",\"y-\",\"z-\",\"z+\"]", "physics.gravity=[0.0,-10.0,0.0]",
                        "time.dt_safety=0.05", "time.duration=0.1", "output.snapshot_interval=0.002",
                        "output.timeseries_interval=0.001", "analysis.window=[0.0,0.1]"}),
                  dir);
  ASSERT_EQ(r.rc, 0) << r.err;
  const std::string out = dir + "/stack.h5";
  const std::size_t n = count_snapshots(out);
  ASSERT_GE(n, 50u);
  double lowest = 1e9;
  for (std::size_t s = 0; s < n; ++s) {
    const Snapshot snap = read_snapshot(out, s);
    ASSERT_EQ(snap.size(), 2u);
    double d2 = 0;
    for (int a = 0; a < 3; ++a) d2 += (snap.x[3 + a] - snap.x[a]) * (snap.x[3 + a] - snap.x[a]);
    const double d = std::sqrt(d2);
    lowest = std::min(lowest, d);
    EXPECT_GE(d, 0.99 * (rs + rb)) << "snapshot " << s << ": the small sphere sank into the big one";
    EXPECT_LE(snap.x[4], 2 * rb + rs + drop + 1e-9) << "snapshot " << s << ": it rose above its drop height";
  }
  EXPECT_LT(lowest, rs + rb + 0.25 * drop) << "it never came down onto the big sphere";
  BoxCheck box;
  box.particles = 2;
  check_every_snapshot(out, box);
}

// Radius ratio 10, part 2: 300 particles with radii in [1.5 mm, 15 mm] fall into the paper's
// box for 0.15 s (dt = "auto" from the smallest). Checks: no particle lost or outside the box
// in any snapshot, and the largest overlap of every snapshot computed by brute force over all
// pairs (not the engine's neighbor list) stays below 0.25 of the reduced radius, so no contact
// was missed: a missed pair would pass through each other (overlap -> 1 and more).
//   Bound: after 0.15 s a particle moves at most 1.5 m/s, 3 m/s relative; a Hooke pair of
//   any sizes overlaps at most v_rel / (r_eff omega0) with r_eff omega0 >= 26.7 m/s (paper
//   material), i.e. 0.11; 0.25 leaves a factor 2 for multiple contacts.
TEST(Hard, RadiusRatioTenBed) {
  const std::string dir = scratch_dir();
  const Result r = run_granmix(
      with({"run", "-q", "--threads", "1", "-o", "ratio.h5"},
           {"particles.count=300", "particles.radius_min=0.0015", "particles.radius_max=0.015", "time.dt=auto",
            "time.settle=0", "time.duration=0.15", "output.snapshot_interval=0.03", "output.timeseries_interval=0.01"}),
      dir);
  ASSERT_EQ(r.rc, 0) << r.err;
  const std::string out = dir + "/ratio.h5";
  BoxCheck box;
  box.particles = 300;
  EXPECT_GE(check_every_snapshot(out, box), 6u);
  const double worst = brute_force_max_overlap(out);
  EXPECT_GT(worst, 0) << "no contact: the case checks nothing";
  EXPECT_LT(worst, 0.25);
}

// The paper's bar read literally (apps/scenes/flush_bar.toml): flush with the x- wall, so at
// the end of each return stroke it closes on the wall and squeezes what fell behind it, and
// the force-limited drive (the scene's stirrer.max_force) stops it there. A small bed (200
// particles, settled 0.2 s) and a period of 1 s (the bar moves 20x faster than the paper's,
// so one return stroke is cheap: it goes out from t = 0 to 0.5 s at 0.2 m/s and back, due at
// the wall at t = 1 s). Checks: the run ends normally (no guard trip); the drive stood still
// in the return stroke (the limit acted) and the bar never went past its schedule; every
// particle of every snapshot (every 0.05 s) is in the box, and no particle penetrates the bar
// (where it stood: bar_position) by more than
//   - 0.15 of its radius in the forward stroke (t <= 0.5 s: the bar moves away from the wall
//     behind it, and ahead of it the gap to the x+ wall stays >= 0.06 m, two largest
//     diameters): a particle meets the bar at most at its fall speed sqrt(2 g H) = 2.8 m/s
//     (H = 0.4 m) plus the bar's 0.2 m/s; a Hooke contact with the bar (reduced radius r,
//     reduced mass m) overlaps at most v / (r omega0) = 3 / 53.3 = 0.056 of r (paper material:
//     r omega0 = sqrt(k_n / (4/3 pi rho)) = 53.3 m/s); 0.15 leaves the same factor 2.7 for
//     several contacts as the stiff case;
//   - 1 of its radius in the return stroke: the centre never reaches a face, nothing crosses
//     the bar. (With the rigid drive the depth grows as the gap closes until the guard stops
//     the run.)
// The penetration is measured from the sphere to the bar's cross-section (it spans z), not
// from the centre, so a particle half through a face shows. Never a particle lost silently.
TEST(Hard, FlushBarReturnStroke) {
  const std::string dir = scratch_dir();
  const int count = reduced() ? 100 : 200;
  const Result r = run_granmix(
      with({"run", std::string(GRANMIX_SCENES_DIR) + "/flush_bar.toml", "-q", "--threads", "1", "-o", "flush.h5"},
           {"particles.count=" + std::to_string(count), "stirrer.period=1.0", "time.settle=0.2", "time.duration=1.05",
            "output.snapshot_interval=0.05", "output.timeseries_interval=0.01"}),
      dir);
  ASSERT_EQ(r.rc, 0) << r.err;
  const std::string out = dir + "/flush.h5";
  const auto t = read_timeseries(out, "t"), bar_x = read_timeseries(out, "bar_x"),
             bar_position = read_timeseries(out, "bar_position"), stalled = read_timeseries(out, "bar_stalled_steps");
  ASSERT_FALSE(t.empty());
  EXPECT_GE(t.back(), 1.0) << "the run did not cover the return stroke";
  double stalled_forward = 0, stalled_return = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    (t[k] <= 0.5 ? stalled_forward : stalled_return) += stalled[k];
    // Behind the schedule, never ahead of it: in the return stroke the bar stands farther right.
    if (t[k] <= 0.5) {
      EXPECT_LE(bar_position[k], bar_x[k]) << "t = " << t[k];
    } else if (t[k] < 1.0) {
      EXPECT_GE(bar_position[k], bar_x[k]) << "t = " << t[k];
    }
    EXPECT_GE(bar_position[k], 0.0);
  }
  EXPECT_GT(stalled_return, 100) << "the drive's limit never acted while the bar closed on the wall";
  std::printf("  flush bar: stood still %g steps in the forward stroke, %g in the return; closest to the wall %g m\n",
              stalled_forward, stalled_return,
              *std::min_element(bar_position.begin() + t.size() / 2, bar_position.end()));
  BoxCheck box;
  box.particles = static_cast<std::size_t>(count);
  check_every_snapshot(out, box);
  // Penetration into the bar (0.04 x 0.05 m, left face at bar_position of the snapshot's row).
  std::map<double, double> bar_at;
  for (std::size_t k = 0; k < t.size(); ++k) bar_at[t[k]] = bar_position[k];
  double worst_open = 0, worst_crush = 0;
  for (std::size_t s = 0; s < count_snapshots(out); ++s) {
    const Snapshot snap = read_snapshot(out, s);
    const auto it = bar_at.find(snap.t);
    ASSERT_NE(it, bar_at.end()) << "snapshot " << s << " has no row at its time";
    const double x0 = it->second, x1 = x0 + 0.04, y0 = 0.0, y1 = 0.05;
    const bool open = snap.t <= 0.5;  // the forward stroke
    for (std::size_t i = 0; i < snap.size(); ++i) {
      const double x = snap.x[3 * i], y = snap.x[3 * i + 1], rad = snap.r[i];
      const double dx = std::max({x0 - x, 0.0, x - x1}), dy = std::max({y0 - y, 0.0, y - y1});
      // Outside: the radius less the distance to the box; inside: the radius plus the depth.
      const double inside = std::min({x - x0, x1 - x, y - y0, y1 - y});
      const double depth = (dx > 0 || dy > 0) ? rad - std::hypot(dx, dy) : rad + inside;
      const double ratio = depth / rad;
      (open ? worst_open : worst_crush) = std::max(open ? worst_open : worst_crush, ratio);
      EXPECT_LT(ratio, open ? 0.15 : 1.0)
          << "snapshot " << s << " (t = " << snap.t << " s, bar at " << x0 << "): particle " << snap.id[i]
          << " penetrates the bar by " << ratio << " of its radius";
    }
  }
  std::printf("  flush bar: deepest penetration into the bar %g of the radius (forward stroke), %g (return)\n",
              worst_open, worst_crush);
}

// A 20000-particle column (paper radii) settling on 2 threads (1 in a Serial-only build) for
// 0.05 s in a 1 m x 1 m box, so that the column is short (about 0.4 m) and the whole of it is
// landing at once. dt = "auto" with dt_safety 0.08 (0.089 of the Rayleigh time: no warning),
// skin 2 mm (fewer rebuilds of the falling bed). Cost: 2100 steps x 20000 particles, 2.1 s of
// wall time on 2 threads here (ctest -R TwentyThousandColumn, 2026-12-16). Checks: the run ends
// normally, no particle is lost or outside the box in any snapshot (every 0.005 s, at every
// row), and the largest overlap (by brute force over all pairs of every snapshot, not the
// engine's neighbor list) stays below 0.15 of the reduced radius.
//   Bound: after 0.05 s a particle moves at most g t = 0.5 m/s, 1 m/s relative; a Hooke pair
//   overlaps at most v_rel / (r_eff omega0) = 1 / 26.7 = 0.037 (paper material: r_eff omega0
//   = 26.7 m/s for any equal pair); a particle squeezed between several neighbours overlaps
//   more (0.082 was seen at 0.08 s, 1.4x the binary estimate of then); 0.15 is 4x the binary
//   bound and 3.5x below the guard. (Reduced build: 2000 particles in a 0.32 m x 0.32 m box.)
TEST(Hard, TwentyThousandColumnSettling) {
  const std::string dir = scratch_dir();
  const int count = reduced() ? 2000 : 20000;
  const double side = reduced() ? 0.32 : 1.0;
  const Result r = run_granmix(
      with({"run", "-q", "--threads", two_threads_if_openmp(), "-o", "column.h5"},
           {"particles.count=" + std::to_string(count), "domain.max=[" + num(side) + ",0.4," + num(side) + "]",
            "stirrer.start=[0.03,0.0]", "stirrer.stroke=0.0", "time.dt=auto", "time.dt_safety=0.08", "time.settle=0",
            "integrator.skin=0.002", "time.duration=0.05", "output.snapshot_interval=0.005",
            "output.timeseries_interval=0.005"}),
      dir);
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  const std::string out = dir + "/column.h5";
  BoxCheck box;
  box.hi = {side, 0.4, side};
  box.particles = static_cast<std::size_t>(count);
  EXPECT_GE(check_every_snapshot(out, box), 11u);  // t = 0, 0.005, ..., 0.05 (and one at the rounded end)
  const double worst = brute_force_max_overlap(out);
  std::printf("  column: largest overlap %g of the reduced radius (brute force)\n", worst);
  EXPECT_GT(worst, 0);
  EXPECT_LT(worst, 0.15);
}

// dt at 1.5x the Gear-6 stability limit of a linear spring (dt_s = 0.28 t_c, see
// apps/scenes/README.md "Time-step check"), i.e. 0.42 t_c, with the start-up check off: 100
// particles fall onto the floor. Checks: the guard trips (exit 3) with its diagnostic; every
// row written is finite and within the guard's overlap limit and no row or snapshot is later
// than the trip; the checkpoint holds the last row's state and `--restart` from it reproduces
// the same trip (the same step, the same message). Then the same scene at dt = 0.7 dt_s
// (just under the refusal limit, with the check at "warn") runs to its end: the limit is
// where it is said to be.
TEST(Hard, TimeStepBeyondStabilityTrips) {
  const std::string dir = scratch_dir();
  const Material m;
  const double rmin = 0.005;
  const double tc = m.hooke_tc(rmin / 2, m.mass(rmin) / 2);  // as the check computes it (r_min of the bed ~ 0.005)
  const double dt_limit = 0.28 * tc;
  const std::vector<std::string> scene{"particles.count=100",
                                       "time.settle=0",
                                       "time.duration=0.3",
                                       "output.timeseries_interval=0.002",
                                       "output.snapshot_interval=0.01",
                                       "output.checkpoint_interval=1.0"};
  auto sets = scene;
  sets.push_back("time.dt=" + num(1.5 * dt_limit));
  sets.push_back("time.dt_check=off");
  const Result r = run_granmix(with({"run", "-q", "--threads", "1", "-o", "unstable.h5"}, sets), dir);
  ASSERT_EQ(r.rc, 3) << r.err;
  EXPECT_NE(r.err.find("stability guard tripped"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("suggested dt"), std::string::npos) << r.err;
  const std::string out = dir + "/unstable.h5", ckpt = dir + "/unstable.checkpoint.h5";
  // "... before step N (t = T s, ...": the trip's time.
  const auto at = r.err.find(" (t = ");
  ASSERT_NE(at, std::string::npos) << r.err;
  const double t_trip = std::stod(r.err.substr(at + 6));
  const auto t = read_timeseries(out, "t"), overlap = read_timeseries(out, "max_overlap_ratio"),
             ke = read_timeseries(out, "kinetic_energy");
  ASSERT_GE(t.size(), 2u) << "the trip came before the first row: the case checks no rows";
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_LT(t[k], t_trip) << "row " << k << " is at or after the trip";
    EXPECT_TRUE(std::isfinite(ke[k])) << "row " << k;
    EXPECT_LE(overlap[k], 0.5) << "row " << k;
  }
  for (std::size_t s = 0; s < count_snapshots(out); ++s) EXPECT_LT(read_snapshot(out, s).t, t_trip) << "snapshot " << s;
  BoxCheck box;
  box.particles = 100;
  check_every_snapshot(out, box);
  ASSERT_TRUE(std::filesystem::exists(ckpt)) << r.err;
  EXPECT_NE(r.err.find("is saved in unstable.checkpoint.h5"), std::string::npos) << r.err;
  // The restart continues the same output from the last good row and trips the same way.
  const Result again = run_granmix({"run", "--restart", ckpt, "-q", "--threads", "1"}, dir);
  EXPECT_EQ(again.rc, 3) << again.err;
  const auto cut = [](const std::string& e) { return e.substr(0, e.find(" (t = ")); };
  EXPECT_EQ(cut(again.err), cut(r.err));
  EXPECT_EQ(read_timeseries(out, "t").size(), t.size()) << "the restart did not end at the same row";

  auto stable = scene;
  stable.push_back("time.dt=" + num(0.7 * dt_limit));
  stable.push_back("time.dt_check=warn");
  const Result ok = run_granmix(with({"run", "-q", "--threads", "1", "-o", "stable.h5"}, stable), dir);
  EXPECT_EQ(ok.rc, 0) << ok.err;
  EXPECT_NE(ok.err.find("warning: time.dt"), std::string::npos) << ok.err;
}

// The guard's scene keys end to end, on the cheap 10 m/s impact (peak overlap 0.36 of the
// reduced radius, speeds 5 m/s): --set guard.max_overlap=0.3 trips on the overlap,
// --set guard.max_speed=4 on the speed at the first step, both with exit 3 and the limit in
// the message; the resolved scene in the output's `scene` attribute carries the values.
TEST(Hard, GuardKeysFromTheCommandLine) {
  const std::string dir = scratch_dir();
  write_bed(dir + "/pair.csv", {{-0.0105, 0, 0, 5, 0, 0, 0.01}, {0.0105, 0, 0, -5, 0, 0, 0.01}});
  const std::vector<std::string> base{"particles.file=" + dir + "/pair.csv", "time.dt_safety=0.05",
                                      "time.duration=0.002", "output.snapshot_interval=0.002",
                                      "analysis.window=[0.0,0.002]"};
  auto overlap = base;
  overlap.push_back("guard.max_overlap=0.3");
  const Result a = run_granmix(with({"run", kImpactScene, "-q", "--threads", "1", "-o", "a.h5"}, overlap), dir);
  EXPECT_EQ(a.rc, 3) << a.err;
  EXPECT_NE(a.err.find("(limit 0.3)"), std::string::npos) << a.err;
  EXPECT_NE(read_root_string_attribute(dir + "/a.h5", "scene").find("max_overlap = 0.3\n"), std::string::npos);
  auto speed = base;
  speed.push_back("guard.max_speed=4");
  const Result b = run_granmix(with({"run", kImpactScene, "-q", "--threads", "1", "-o", "b.h5"}, speed), dir);
  EXPECT_EQ(b.rc, 3) << b.err;
  EXPECT_NE(b.err.find("moves at 5 m/s (limit 4 m/s)"), std::string::npos) << b.err;
  EXPECT_NE(b.err.find("before step 1 "), std::string::npos) << b.err;
}

// The host-side energy-jump rule: 100 spheres (r = 1 cm, 4 cm apart) falling freely 3 m above
// the floor, rows every 0.05 s, guard.energy_jump = 1.5. E_k = 0.5 M (g t)^2: 0.125 M at
// t = 0.05 s, below 1.5 x the floor M |g| r_max = 0.1 M; 0.5 M at 0.1 s, above
// 1.5 x max(0.125 M, 0.1 M): the rule trips at the row of t = 0.1 s. Checks: exit 3 with the
// energies in the message, the rows are t = 0 and 0.05 only (the tripped row is not written),
// and the checkpoint is the state of t = 0.05 s. With the default energy_jump (1000) the
// same run ends normally.
TEST(Hard, EnergyJumpRuleTrips) {
  const std::string dir = scratch_dir();
  std::vector<std::array<double, 7>> bed;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 5; ++k) bed.push_back({0.02 + 0.04 * i, 3.0 + 0.04 * j, 0.02 + 0.04 * k, 0, 0, 0, 0.01});
  write_bed(dir + "/cloud.csv", bed);
  const std::vector<std::string> scene{
      "particles.file=" + dir + "/cloud.csv", "domain.max=[0.2,4.0,0.2]",     "time.settle=0", "time.duration=0.15",
      "output.timeseries_interval=0.05",      "output.snapshot_interval=0.05"};
  auto sets = scene;
  sets.push_back("guard.energy_jump=1.5");
  const Result r = run_granmix(with({"run", "-q", "--threads", "1", "-o", "jump.h5"}, sets), dir);
  ASSERT_EQ(r.rc, 3) << r.err;
  EXPECT_NE(r.err.find("kinetic energy jumped"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("fastest particle id "), std::string::npos) << r.err;
  const auto t = read_timeseries(dir + "/jump.h5", "t");
  ASSERT_EQ(t.size(), 2u) << r.err;
  EXPECT_EQ(t[1], 0.05);
  EXPECT_EQ(count_snapshots(dir + "/jump.h5"), 2u);
  EXPECT_NE(r.err.find("the last good state (step 5000, t = 0.05 s)"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/jump.checkpoint.h5"));
  const Result quiet = run_granmix(with({"run", "-q", "--threads", "1", "-o", "fall.h5"}, scene), dir);
  EXPECT_EQ(quiet.rc, 0) << quiet.err;
}
