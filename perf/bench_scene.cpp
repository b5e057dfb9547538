// granmix_bench_scene: whole-scene benchmark of the settled, stirred paper bed.
//
//   granmix_bench_scene [--law hooke|hertz] [--n-replicas K] [--backend serial|openmp|cuda]
//                       [--threads T] [--steps S] [--warmup W] [--repeat R] [--bar moving|still]
//                       [--format json|table] [--kernel-timers] [--cache-dir DIR]
//                       [--write-bed FILE] [--settle-only] [--order kept|cells|morton|hilbert]
//                       [--resort-disorder F] [--step in-order|launches] [--groups G]
//
// Starts from the settled paper bed (settled once and cached, see bench_common.hpp), replicated
// K times along z in a box K times as deep (the bar spans the full depth, so every copy is
// stirred), resets the clock to t = 0 and starts the bar, runs W warm-up steps, then times R
// segments of S steps (wall clock and process CPU time). Memory: live Kokkos View bytes of the
// engine after one forced extra rebuild (so that the old rows' carry exists too) and the warm-up
// (Kokkos Tools allocation hooks; removed before timing), and the RSS.
// --kernel-timers adds per-kernel times (Kokkos Tools kernel hooks; a small per-launch cost).
#include "common/bench_common.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace {

using namespace granmix;
using namespace granmix::perf;

struct Options {
  std::string law = "hooke";
  std::string scheme = "gear6";
  int replicas = 1;
  std::string backend = "openmp";
  int threads = 1;
  std::int64_t steps = 2000;
  std::int64_t warmup = 500;
  int repeat = 1;
  std::string bar = "moving";
  std::string format = "json";
  bool kernel_timers = false;
  std::string cache_dir = default_cache_dir();
  std::string write_bed;
  bool settle_only = false;
  std::string order = "cells";
  double resort_disorder = 0;
  std::string step = "in-order";
  int groups = 0;
};

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

std::string json_list(const std::vector<double>& v) {
  std::ostringstream o;
  o << std::setprecision(6) << "[";
  for (std::size_t i = 0; i < v.size(); ++i) o << (i ? ", " : "") << v[i];
  o << "]";
  return o.str();
}

//! Groups of View labels for the memory table.
std::string label_group(const std::string& label) {
  if (label.rfind("granmix::particles::", 0) == 0) return "particle_state";
  if (label.rfind("granmix::neighbors::", 0) == 0) return "neighbor_lists";
  if (label.rfind("granmix::cells::", 0) == 0) return "cells";
  return "engine_other";
}

StorageOrder storage_order_named(const std::string& name) {
  if (name == "kept") return StorageOrder::kept;
  if (name == "morton") return StorageOrder::morton;
  if (name == "hilbert") return StorageOrder::hilbert;
  return StorageOrder::cells;
}

//! How far apart in storage the two particles of a contact are (the contact kernel and the force
//! gather read the partner by storage index): the mean of |owner - partner| and the fractions
//! of contacts within 16 and within 1024 rows. Counts, not times: a locality figure that the
//! machine's load does not move.
struct PartnerDistance {
  double mean_rows = 0, within_16 = 0, within_1024 = 0;
};

template <class Mem>
PartnerDistance partner_distance(const NeighborList<Mem>& list) {
  PartnerDistance d;
  if (list.contacts == 0) return d;
  const auto owner = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.owner);
  const auto partner = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.partner);
  for (int c = 0; c < list.contacts; ++c) {
    const double rows = std::abs(static_cast<double>(owner(c)) - static_cast<double>(partner(c)));
    d.mean_rows += rows;
    d.within_16 += rows <= 16 ? 1 : 0;
    d.within_1024 += rows <= 1024 ? 1 : 0;
  }
  d.mean_rows /= list.contacts;
  d.within_16 /= list.contacts;
  d.within_1024 /= list.contacts;
  return d;
}

template <class Exec>
int run(const Options& o) {
  const NormalLaw law = o.law == "hertz" ? NormalLaw::hertz : NormalLaw::hooke;
  const std::string load_start = load_average();
  track_allocations(true);
  Workload w = make_workload(law, o.replicas, o.cache_dir, &std::cerr);
  if (!o.write_bed.empty()) {
    write_bed_csv(o.write_bed, w.bed);
    std::cerr << "wrote " << w.bed.size() << " particles to " << o.write_bed << "\n";
    return 0;
  }
  if (o.settle_only) return 0;
  const int n = w.bed.size();

  const std::int64_t bytes_before = live_view_bytes();
  const auto labels_before = live_view_bytes_by_label();
  const std::int64_t rss_before = rss_bytes();
  EngineConfig config = w.config;
  config.scheme = o.scheme == "verlet" ? TimeScheme::verlet : TimeScheme::gear6;
  config.storage_order = storage_order_named(o.order);
  config.resort_disorder = o.resort_disorder;
  config.in_order_step = o.step == "in-order";
  config.in_order_groups = o.groups;
  Simulation<Exec> sim(config, w.bed);
  // A second rebuild allocates the old rows' carry too (a rebuild keeps the old list's ids
  // and histories), so the memory below is the steady state even if the warm-up has no rebuild.
  sim.rebuild_now();
  sim.reset_clock(0);
  sim.set_bar_moving(o.bar == "moving");
  sim.advance(o.warmup);
  const std::int64_t engine_bytes = live_view_bytes() - bytes_before;
  std::map<std::string, std::int64_t> groups;
  for (const auto& [label, bytes] : live_view_bytes_by_label()) {
    const auto it = labels_before.find(label);
    const std::int64_t extra = bytes - (it == labels_before.end() ? 0 : it->second);
    if (extra != 0) groups[label_group(label)] += extra;
  }
  const std::int64_t rss_after = rss_bytes();
  track_allocations(false);

  if (o.kernel_timers) {
    kernel_timers(true);
    reset_kernel_timers();
  }
  std::vector<double> wall, cpu, per, rebuilds, sorts;
  for (int r = 0; r < o.repeat; ++r) {
    const std::int64_t rb0 = sim.rebuild_count(), so0 = sim.sort_count();
    const double c0 = cpu_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    sim.advance(o.steps);
    Kokkos::fence();  // a device's kernels may still run when advance() returns
    const auto t1 = std::chrono::steady_clock::now();
    const double c1 = cpu_seconds();
    wall.push_back(std::chrono::duration<double>(t1 - t0).count());
    cpu.push_back(c1 - c0);
    per.push_back(1e6 * wall.back() / (static_cast<double>(n) * static_cast<double>(o.steps)));
    rebuilds.push_back(static_cast<double>(sim.rebuild_count() - rb0));
    sorts.push_back(static_cast<double>(sim.sort_count() - so0));
  }
  const PartnerDistance distance = partner_distance(sim.neighbor_list());
  if (o.kernel_timers) kernel_timers(false);
  const auto kernels = kernel_times();
  const double timed_steps = static_cast<double>(o.steps) * o.repeat;
  double wall_total = 0;
  for (const double s : wall) wall_total += s;
  const double ke = kinetic_energy(sim.host_state());
  const int threads = std::is_same_v<Exec, Kokkos::Serial> ? 1 : Exec().concurrency();

  if (o.format == "json") {
    std::cout << std::setprecision(8) << "{\"code\": \"granmix\", \"law\": \"" << o.law << "\", \"scheme\": \""
              << o.scheme << "\", \"backend\": \"" << o.backend << "\", \"threads\": " << threads
              << ", \"replicas\": " << o.replicas << ", \"particles\": " << n << ", \"dt\": " << w.config.dt
              << ", \"steps\": " << o.steps << ", \"warmup\": " << o.warmup << ", \"repeat\": " << o.repeat
              << ", \"bar\": \"" << o.bar << "\", \"wall_s\": " << json_list(wall) << ", \"cpu_s\": " << json_list(cpu)
              << ", \"us_per_particle_step\": " << json_list(per)
              << ", \"median_us_per_particle_step\": " << median(per) << ", \"rebuilds\": " << json_list(rebuilds)
              << ", \"order\": \"" << o.order << "\", \"resort_disorder\": " << o.resort_disorder << ", \"step\": \""
              << o.step << "\", \"groups\": " << o.groups << ", \"sorts\": " << json_list(sorts)
              << ", \"partner_distance\": {\"mean_rows\": " << distance.mean_rows
              << ", \"within_16\": " << distance.within_16 << ", \"within_1024\": " << distance.within_1024 << "}"
              << ", \"neighbor_capacity\": " << sim.neighbor_capacity() << ", \"engine_view_bytes\": " << engine_bytes
              << ", \"engine_view_bytes_per_particle\": " << static_cast<double>(engine_bytes) / n
              << ", \"view_bytes_per_particle_by_group\": {";
    bool first = true;
    for (const auto& [g, b] : groups) {
      std::cout << (first ? "" : ", ") << "\"" << g << "\": " << static_cast<double>(b) / n;
      first = false;
    }
    std::cout << "}, \"rss_delta_bytes_per_particle\": " << static_cast<double>(rss_after - rss_before) / n
              << ", \"rss_bytes\": " << rss_bytes() << ", \"peak_rss_bytes\": " << peak_rss_bytes()
              << ", \"kinetic_energy_end_J\": " << ke
              << ", \"settle\": {\"from_cache\": " << (w.settle.from_cache ? "true" : "false")
              << ", \"time_s\": " << w.settle.sim_time << ", \"energy_J\": " << w.settle.energy << ", \"path\": \""
              << w.settle.path << "\"}"
              << ", \"loadavg_start\": \"" << load_start << "\", \"loadavg_end\": \"" << load_average() << "\"";
    if (o.kernel_timers) {
      std::cout << ", \"kernels\": [";
      bool firstk = true;
      for (const auto& [name, k] : kernels) {
        std::cout << (firstk ? "" : ", ") << "{\"name\": \"" << name << "\", \"calls\": " << k.calls
                  << ", \"seconds\": " << k.seconds
                  << ", \"ns_per_particle_step\": " << 1e9 * k.seconds / (n * timed_steps)
                  << ", \"fraction\": " << k.seconds / wall_total << "}";
        firstk = false;
      }
      std::cout << "]";
    }
    std::cout << "}\n";
  } else {
    std::cout << "granmix_bench_scene: " << o.law << ", " << o.scheme << ", " << o.backend << " x " << threads << ", "
              << n << " particles (" << o.replicas << " replica(s)), dt " << w.config.dt << ", bar " << o.bar << "\n"
              << "  load average at start: " << load_start << ", at end: " << load_average() << "\n";
    for (int r = 0; r < o.repeat; ++r)
      std::cout << "  segment " << r << ": " << o.steps << " steps in " << wall[r] << " s (cpu " << cpu[r] << " s), "
                << per[r] << " us/particle-step, " << rebuilds[r] << " rebuilds, " << sorts[r] << " sorts\n";
    std::cout << "  storage order " << o.order << " (re-sorted above " << o.resort_disorder
              << " out of order): owner-partner distance " << distance.mean_rows << " rows on average, "
              << 100 * distance.within_16 << " % within 16, " << 100 * distance.within_1024 << " % within 1024\n";
    std::cout << "  median " << median(per) << " us/particle-step\n"
              << "  memory: engine Views " << static_cast<double>(engine_bytes) / n << " B/particle (";
    for (const auto& [g, b] : groups) std::cout << g << " " << static_cast<double>(b) / n << " ";
    std::cout << "), neighbor capacity " << sim.neighbor_capacity() << ", RSS delta "
              << static_cast<double>(rss_after - rss_before) / n << " B/particle, peak RSS "
              << peak_rss_bytes() / 1048576 << " MiB\n";
    if (o.kernel_timers) {
      std::vector<std::pair<std::string, KernelTime>> sorted(kernels.begin(), kernels.end());
      std::sort(sorted.begin(), sorted.end(),
                [](const auto& a, const auto& b) { return a.second.seconds > b.second.seconds; });
      double covered = 0;
      std::cout << "  kernel                                   calls   seconds  ns/particle-step  share\n";
      for (const auto& [name, k] : sorted) {
        if (name.rfind("[in deep_copy]", 0) != 0) covered += k.seconds;
        std::printf("  %-40s %7lld %9.4f %12.2f %9.1f%%\n", name.c_str(), static_cast<long long>(k.calls), k.seconds,
                    1e9 * k.seconds / (n * timed_steps), 100 * k.seconds / wall_total);
      }
      std::printf("  %-40s %7s %9.4f %12.2f %9.1f%%\n", "(outside kernels: host loop, launches)", "",
                  wall_total - covered, 1e9 * (wall_total - covered) / (n * timed_steps),
                  100 * (wall_total - covered) / wall_total);
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"granmix whole-scene benchmark: the settled, stirred paper bed"};
  app.add_option("--law", o.law, "normal contact law")->check(CLI::IsMember({"hooke", "hertz"}));
  app.add_option("--scheme", o.scheme, "time integrator (the settled bed is Gear's either way)")
      ->check(CLI::IsMember({"gear6", "verlet"}));
  app.add_option("--n-replicas", o.replicas, "copies of the paper bed side by side along z (N = 1600 K)")
      ->check(CLI::Range(1, 10000));
  app.add_option("--backend", o.backend, "Kokkos backend")->check(CLI::IsMember({"serial", "openmp", "cuda"}));
  app.add_option("--threads", o.threads, "OpenMP threads")->check(CLI::Range(1, 1024));
  app.add_option("--steps", o.steps, "timed steps per segment")->check(CLI::Range(1, 100000000));
  app.add_option("--warmup", o.warmup, "untimed steps before timing")->check(CLI::Range(0, 100000000));
  app.add_option("--repeat", o.repeat, "timed segments (one after the other)")->check(CLI::Range(1, 1000));
  app.add_option("--bar", o.bar, "bar moving (stirred) or still")->check(CLI::IsMember({"moving", "still"}));
  app.add_option("--format", o.format, "output format")->check(CLI::IsMember({"json", "table"}));
  app.add_flag("--kernel-timers", o.kernel_timers, "per-kernel times (Kokkos Tools hooks)");
  app.add_option("--cache-dir", o.cache_dir, "folder of the settled-bed cache");
  app.add_option("--write-bed", o.write_bed, "write the (replicated) settled bed as CSV and exit");
  app.add_flag("--settle-only", o.settle_only, "make sure the settled bed is cached, then exit");
  app.add_option("--order", o.order, "storage order of the particles (include/granmix/storage_order.hpp)")
      ->check(CLI::IsMember({"kept", "cells", "morton", "hilbert"}));
  app.add_option("--resort-disorder", o.resort_disorder,
                 "re-sort at a list build when more than this fraction of the particles is out of order")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--step", o.step,
                 "the step's passes on more than one CPU thread: in-order (each thread its particles' contacts "
                 "and finish, one launch) or launches (whole-bed contacts, then the finish: the GPU's)")
      ->check(CLI::IsMember({"in-order", "launches"}));
  app.add_option("--groups", o.groups,
                 "the in-order step's particle groups (0: one per thread, none on one thread; a count runs it "
                 "on any thread count)")
      ->check(CLI::Range(0, 4096));
  CLI11_PARSE(app, argc, argv);
  if (o.backend == "serial" && o.threads != 1) {
    std::cerr << "--backend serial runs one thread\n";
    return 2;
  }
  int kargc = 1;
  char* kargv[] = {argv[0], nullptr};
  // Serial still starts Kokkos's OpenMP pool (host copies run on it): keep it at one thread.
  start_kokkos(o.backend == "serial" ? 1 : o.threads, kargc, kargv);
  int rc = 0;
  try {
#ifdef KOKKOS_ENABLE_CUDA
    if (o.backend == "cuda") {
      if (o.kernel_timers)
        throw std::runtime_error("--kernel-timers times host backends only (kernels run asynchronously on a GPU)");
      rc = run<Kokkos::Cuda>(o);
    } else
#endif
#ifdef KOKKOS_ENABLE_OPENMP
        if (o.backend == "openmp") {
      if (Kokkos::OpenMP().concurrency() != o.threads) {
        std::cerr << "asked for " << o.threads << " OpenMP threads, Kokkos runs " << Kokkos::OpenMP().concurrency()
                  << "\n";
        rc = 2;
      } else {
        rc = run<Kokkos::OpenMP>(o);
      }
    } else
#endif
      rc = run<Kokkos::Serial>(o);
  } catch (const std::exception& e) {
    std::cerr << "granmix_bench_scene: " << e.what() << "\n";
    rc = 1;
  }
  Kokkos::finalize();
  return rc;
}
