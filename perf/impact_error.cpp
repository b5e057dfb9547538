// Error of one binary collision against the time step: restitution coefficient and contact
// duration of a head-on impact of the scene's smallest spheres, for dt = t_c / k, against a
// reference run at a much finer step (t_c / k_ref). The speed-against-error table of
// perf/RESULTS.md ("Speed against error") is made from this and perf/speed_vs_error.py.
//
//   granmix_impact_error [--law hooke|hertz] [--speed V] [--k 10,20,...] [--k-ref 4000]
//
// t_c is the engine's own shortest contact time (the one dt = "auto" uses): Hooke's damped
// half period, or the Hertz time at the approach speed V. Contact begin and end are located
// between steps by linear interpolation of the overlap, so the duration is not quantised to dt.
// The error depends on where between two steps the contact begins: each k is run at
// kPhases onset phases, and the table gives the largest relative error over them (and the
// mean restitution).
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
  long steps = 0;
};

double overlap_of(const HostParticles& s) {
  const double dx = s.x(0, 0) - s.x(1, 0), dy = s.x(0, 1) - s.x(1, 1), dz = s.x(0, 2) - s.x(1, 2);
  return s.radius(0) + s.radius(1) - std::sqrt(dx * dx + dy * dy + dz * dz);
}

//! Two spheres of radius r approaching head-on at relative speed v; the gap closes after
//! 5 + phase steps (phase in [0, 1): where between two steps the contact begins).
ImpactResult impact(NormalLaw law, const Material& m, double r, double v, double dt, double phase) {
  EngineConfig c;
  c.particle = ContactParams::from_material(m.youngs, m.poisson, m.shear, m.gamma_n, m.gamma_t, m.mu);
  c.wall = c.particle;
  c.law = law;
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
  std::string law_name = "hooke", k_list = "10,15,20,30,50,100,200";
  double speed = 1.0, radius = 0.005;
  int k_ref = 4000;
  app.add_option("--law", law_name, "normal contact law")->check(CLI::IsMember({"hooke", "hertz"}));
  app.add_option("--speed", speed, "approach speed [m/s]")->check(CLI::PositiveNumber);
  app.add_option("--radius", radius, "sphere radius [m] (the paper's smallest: 0.005)")->check(CLI::PositiveNumber);
  app.add_option("--k", k_list, "dt = t_c / k for each k (comma-separated)");
  app.add_option("--k-ref", k_ref, "reference run at dt = t_c / k_ref")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);

  enable_flush_to_zero();
  Kokkos::initialize(argc, argv);
  int rc = 0;
  {
    const Material m;
    const NormalLaw law = law_name == "hooke" ? NormalLaw::hooke : NormalLaw::hertz;
    const ContactParams p = ContactParams::from_material(m.youngs, m.poisson, m.shear, m.gamma_n, m.gamma_t, m.mu);
    const double mass = contact_time::sphere_mass(m.density, radius), r_eff = 0.5 * radius, m_eff = 0.5 * mass;
    const double tc = law == NormalLaw::hooke ? contact_time::hooke(p.kn, r_eff, m_eff, p.gamma_n)
                                              : contact_time::hertz(p.kn, r_eff, m_eff, speed);
    const ImpactResult ref = impact(law, m, radius, speed, tc / k_ref, 0.5);
    std::printf("# %s head-on impact, r = %g m, v = %g m/s, t_c = %.6e s (engine formula)\n", law_name.c_str(), radius,
                speed, tc);
    std::printf("# reference dt = t_c/%d: e = %.8f, duration = %.8e s\n", k_ref, ref.restitution, ref.duration);
    std::printf("# %d onset phases per k: mean restitution, largest relative errors\n", kPhases);
    std::printf("k,dt,restitution,restitution_rel_error,duration,duration_rel_error,max_overlap_over_r_eff\n");
    for (const int k : parse_list(k_list)) {
      double e_sum = 0, e_err = 0, t_sum = 0, t_err = 0, h_max = 0;
      for (int q = 0; q < kPhases; ++q) {
        const ImpactResult r = impact(law, m, radius, speed, tc / k, (q + 0.5) / kPhases);
        if (std::isnan(r.restitution)) rc = 1;
        e_sum += r.restitution;
        t_sum += r.duration;
        e_err = std::fmax(e_err, std::fabs(r.restitution / ref.restitution - 1));
        t_err = std::fmax(t_err, std::fabs(r.duration / ref.duration - 1));
        h_max = std::fmax(h_max, r.max_overlap / r_eff);
      }
      std::printf("%d,%.6e,%.8f,%.3e,%.8e,%.3e,%.5f\n", k, tc / k, e_sum / kPhases, e_err, t_sum / kPhases, t_err, h_max);
    }
  }
  Kokkos::finalize();
  return rc;
}
