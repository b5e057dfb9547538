// Error of one binary collision against the time step: normal restitution, contact duration
// and largest overlap of an impact of two of the scene's smallest spheres, and for an oblique
// impact the tangential restitution and the rebound spin, for dt = t_c / k, against a reference
// run at a much finer step (t_c / k_ref) of the same scheme. The speed-against-error table of
// perf/RESULTS.md ("Speed against error") is made from this and perf/speed_vs_error.py.
//
//   granmix_impact_error [--law hooke|hertz] [--scheme gear6|verlet] [--tangential-start step|touch] [--speed V]
//                        [--tangential-ratio T] [--k 10,20,...] [--k-ref 4000]
//
// The spheres approach along x at relative speed V; with T > 0 they also pass each other along y
// at relative speed T V (no initial spin), so friction and the tangential spring act: the
// tangential restitution is e_t = -u_t(after) / u_t(before), u_t the contact point's relative
// tangential velocity, and the rebound spin is sphere 0's w_z after the contact, in units of
// T V / r; e_t's error is absolute (e_t is near 0 for a sticking contact), the others relative.
// t_c is the engine's own shortest contact time (the one dt = "auto" uses): Hooke's
// damped half period, or the Hertz time at the approach speed V. Contact begin and end are
// located between steps by linear interpolation of the overlap, so the duration is not
// quantised to dt. The error depends on where between two steps the contact begins: each k is
// run at kPhases onset phases, and the table gives the largest relative error over them (and
// the mean of each quantity).
#include <granmix/runtime.hpp>
#include <granmix/simulation.hpp>
#include <scene/contact_time.hpp>

#include <CLI/CLI.hpp>
#include <Kokkos_Core.hpp>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace granmix;

struct Material {
  double density = 700, youngs = 1e7, poisson = 0.2, shear = 3e6, gamma_n = 100, gamma_t = 100, mu = 0.5;
};

struct ImpactResult {
  double restitution = NAN, duration = NAN, max_overlap = 0;
  double tangential_restitution = NAN, spin = NAN;  //!< oblique impacts only
  long steps = 0;
};

struct Impact {
  NormalLaw law = NormalLaw::hooke;
  TimeScheme scheme = TimeScheme::gear6;
  double radius = 0.005, speed = 1.0, tangential_ratio = 0;
  bool from_touch = false;  //!< contact.tangential_start = "touch"
};

double overlap_of(const HostParticles& s) {
  const double dx = s.x(0, 0) - s.x(1, 0), dy = s.x(0, 1) - s.x(1, 1), dz = s.x(0, 2) - s.x(1, 2);
  return s.radius(0) + s.radius(1) - std::sqrt(dx * dx + dy * dy + dz * dz);
}

//! Two spheres of radius r approaching at relative speed v along x (and passing at
//! tangential_ratio v along y); the gap closes after 5 + phase steps (phase in [0, 1): where
//! between two steps the contact begins).
ImpactResult impact(const Impact& setup, const Material& m, double dt, double phase) {
  const double r = setup.radius, v = setup.speed, vt = setup.tangential_ratio * v;
  EngineConfig c;
  c.particle = ContactParams::from_material(m.youngs, m.poisson, m.shear, m.gamma_n, m.gamma_t, m.mu);
  c.particle.tangential_from_touch = setup.from_touch;
  c.wall = c.particle;
  c.law = setup.law;
  c.scheme = setup.scheme;
  c.dt = dt;
  c.gravity = {0, 0, 0};
  c.grid_lo = {-0.1, -0.1, -0.1};
  c.grid_hi = {0.1, 0.1, 0.1};
  c.guard_overlap = 0;  // off: the coarse steps are the point
  const double gap = (5 + phase) * v * dt;
  HostParticles s(2);
  for (int i = 0; i < 2; ++i) {
    const double side = i == 0 ? -1 : 1;
    s.x(i, 0) = side * (r + 0.5 * gap);
    s.v(i, 0) = -side * 0.5 * v;
    s.v(i, 1) = -side * 0.5 * vt;
    s.radius(i) = r;
    s.gid(i) = i;
  }
  set_sphere_properties(s, m.density);
  Simulation<Kokkos::DefaultHostExecutionSpace> sim(c, s);

  ImpactResult out;
  double h_prev = overlap_of(sim.host_state()), t_begin = NAN;
  const long max_steps = static_cast<long>(1e8);
  for (long k = 1; k <= max_steps; ++k) {
    sim.advance(1);
    const auto now = sim.host_state();
    const double h = overlap_of(now);
    if (h > 0 && !(h_prev > 0)) t_begin = (k - 1 + h_prev / (h_prev - h)) * dt;  // zero crossing
    if (h > 0 && h > out.max_overlap) out.max_overlap = h;
    if (!(h > 0) && h_prev > 0 && !std::isnan(t_begin)) {
      out.duration = (k - 1 + h_prev / (h_prev - h)) * dt - t_begin;
      // Both spheres' velocities are exact at the step; the contact force is zero again.
      const int a = now.gid(0) == 0 ? 0 : 1, b = 1 - a;
      out.restitution = (now.v(b, 0) - now.v(a, 0)) / v;
      if (vt > 0) {
        // Contact point of a on the +x side (offset +r x), of b on the -x side: u_t = (v_a - v_b)_y + r (w_a + w_b)_z.
        const double ut = now.v(a, 1) - now.v(b, 1) + r * (now.w(a, 2) + now.w(b, 2));
        out.tangential_restitution = -ut / vt;
        out.spin = now.w(a, 2) * r / vt;
      }
      out.steps = k;
      return out;
    }
    h_prev = h;
  }
  return out;
}

constexpr int kPhases = 8;

std::vector<int> parse_list(const std::string& text) {
  std::vector<int> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) out.push_back(std::stoi(item));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"granmix: error of a binary collision against the time step"};
  std::string law_name = "hooke", scheme_name = "gear6", start_name = "step", k_list = "10,15,20,30,50,100,200";
  Impact setup;
  int k_ref = 4000;
  app.add_option("--law", law_name, "normal contact law")->check(CLI::IsMember({"hooke", "hertz"}));
  app.add_option("--scheme", scheme_name, "time integration scheme")->check(CLI::IsMember({"gear6", "verlet"}));
  app.add_option("--tangential-start", start_name,
                 "a new contact's first tangential increment (contact.tangential_start)")
      ->check(CLI::IsMember({"step", "touch"}));
  app.add_option("--speed", setup.speed, "approach speed [m/s]")->check(CLI::PositiveNumber);
  app.add_option("--tangential-ratio", setup.tangential_ratio,
                 "relative tangential speed / approach speed (0: head-on)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--radius", setup.radius, "sphere radius [m] (the paper's smallest: 0.005)")
      ->check(CLI::PositiveNumber);
  app.add_option("--k", k_list, "dt = t_c / k for each k (comma-separated)");
  app.add_option("--k-ref", k_ref, "reference run at dt = t_c / k_ref")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);

  enable_flush_to_zero();
  Kokkos::initialize(argc, argv);
  int rc = 0;
  {
    const Material m;
    setup.law = law_name == "hooke" ? NormalLaw::hooke : NormalLaw::hertz;
    setup.scheme = scheme_name == "gear6" ? TimeScheme::gear6 : TimeScheme::verlet;
    setup.from_touch = start_name == "touch";
    const double radius = setup.radius, speed = setup.speed;
    const bool oblique = setup.tangential_ratio > 0;
    const ContactParams p = ContactParams::from_material(m.youngs, m.poisson, m.shear, m.gamma_n, m.gamma_t, m.mu);
    const double mass = contact_time::sphere_mass(m.density, radius), r_eff = 0.5 * radius, m_eff = 0.5 * mass;
    const double tc = setup.law == NormalLaw::hooke ? contact_time::hooke(p.kn, r_eff, m_eff, p.gamma_n)
                                                    : contact_time::hertz(p.kn, r_eff, m_eff, speed);
    const ImpactResult ref = impact(setup, m, tc / k_ref, 0.5);
    std::printf(
        "# %s %s impact (%s, tangential_start %s), r = %g m, v = %g m/s, tangential %g v, t_c = %.6e s (engine "
        "formula)\n",
        law_name.c_str(), oblique ? "oblique" : "head-on", scheme_name.c_str(), start_name.c_str(), radius, speed,
        setup.tangential_ratio, tc);
    std::printf(
        "# reference dt = t_c/%d: e = %.8f, duration = %.8e s, max overlap / r_eff = %.8f, e_t = %.8f, spin = %.8f\n",
        k_ref, ref.restitution, ref.duration, ref.max_overlap / r_eff, ref.tangential_restitution, ref.spin);
    std::printf(
        "# %d onset phases per k: mean of each quantity, largest relative errors (e_t: absolute, in units of the "
        "incoming tangential speed)\n",
        kPhases);
    std::printf(
        "k,dt,restitution,restitution_rel_error,duration,duration_rel_error,max_overlap_over_r_eff,"
        "max_overlap_rel_error,tangential_restitution,tangential_restitution_error,spin,spin_rel_error\n");
    const auto rel = [](double a, double b) { return std::fabs(a / b - 1); };
    for (const int k : parse_list(k_list)) {
      // The tangential columns stay NaN for a head-on impact.
      const double none = oblique ? 0 : std::nan("");
      double e_sum = 0, e_err = 0, t_sum = 0, t_err = 0, h_sum = 0, h_err = 0;
      double et_sum = none, et_err = none, w_sum = none, w_err = none;
      for (int q = 0; q < kPhases; ++q) {
        const ImpactResult r = impact(setup, m, tc / k, (q + 0.5) / kPhases);
        if (std::isnan(r.restitution)) rc = 1;
        e_sum += r.restitution;
        t_sum += r.duration;
        h_sum += r.max_overlap / r_eff;
        e_err = std::fmax(e_err, rel(r.restitution, ref.restitution));
        t_err = std::fmax(t_err, rel(r.duration, ref.duration));
        h_err = std::fmax(h_err, rel(r.max_overlap, ref.max_overlap));
        if (oblique) {
          et_sum += r.tangential_restitution;
          w_sum += r.spin;
          et_err = std::fmax(et_err, std::fabs(r.tangential_restitution - ref.tangential_restitution));
          w_err = std::fmax(w_err, rel(r.spin, ref.spin));
        }
      }
      std::printf("%d,%.6e,%.8f,%.3e,%.8e,%.3e,%.5f,%.3e,%.8f,%.3e,%.8f,%.3e\n", k, tc / k, e_sum / kPhases, e_err,
                  t_sum / kPhases, t_err, h_sum / kPhases, h_err, et_sum / kPhases, et_err, w_sum / kPhases, w_err);
    }
  }
  Kokkos::finalize();
  return rc;
}
