// Shared benchmark plumbing: the settled paper bed cache, replication, Kokkos start-up,
// allocation accounting and kernel timers (Kokkos Tools hooks).
#include "bench_common.hpp"

#include <granmix/runtime.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#ifndef GRANMIX_PERF_CACHE_DIR
#define GRANMIX_PERF_CACHE_DIR "perf-cache"
#endif

namespace granmix::perf {

Scene paper_scene(NormalLaw law) {
  Scene s = default_scene();
  s.contact_normal = law;
  return s;
}

Scene replicated_scene(const Scene& base, int replicas) {
  if (replicas < 1) throw std::invalid_argument("replicas must be >= 1");
  Scene s = base;
  const double lz = base.domain.max[2] - base.domain.min[2];
  s.domain.max[2] = base.domain.min[2] + lz * replicas;
  return s;
}

HostParticles replicate_bed(const HostParticles& bed, const Scene& base, int replicas) {
  const int n = bed.size();
  const double lz = base.domain.max[2] - base.domain.min[2];
  HostParticles out(n * replicas);
  for (int k = 0; k < replicas; ++k) {
    for (int i = 0; i < n; ++i) {
      const int o = k * n + i;
      auto copy_vec = [&](const auto& src, const auto& dst) {
        for (int d = 0; d < 3; ++d) dst(o, d) = src(i, d);
      };
      copy_vec(bed.x, out.x);
      copy_vec(bed.v, out.v);
      copy_vec(bed.d2x, out.d2x);
      copy_vec(bed.d3x, out.d3x);
      copy_vec(bed.d4x, out.d4x);
      copy_vec(bed.d5x, out.d5x);
      copy_vec(bed.w, out.w);
      copy_vec(bed.d1w, out.d1w);
      copy_vec(bed.d2w, out.d2w);
      copy_vec(bed.d3w, out.d3w);
      copy_vec(bed.d4w, out.d4w);
      copy_vec(bed.d5w, out.d5w);
      out.x(o, 2) += k * lz;
      out.radius(o) = bed.radius(i);
      out.mass(o) = bed.mass(i);
      out.inertia(o) = bed.inertia(i);
      out.gid(o) = static_cast<GlobalId>(k) * n + bed.gid(i);
      for (int s = 0; s < kWallSlots; ++s)
        for (int d = 0; d < 3; ++d) out.wall_history(o, s, d) = bed.wall_history(i, s, d);
    }
  }
  return out;
}

std::string default_cache_dir() {
  if (const char* env = std::getenv("GRANMIX_PERF_CACHE")) return env;
  return GRANMIX_PERF_CACHE_DIR;
}

std::string fnv1a_hex(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

double kinetic_energy(const HostParticles& p) {
  double e = 0;
  for (int i = 0; i < p.size(); ++i) {
    double v2 = 0, w2 = 0;
    for (int d = 0; d < 3; ++d) {
      v2 += p.v(i, d) * p.v(i, d);
      w2 += p.w(i, d) * p.w(i, d);
    }
    e += 0.5 * p.mass(i) * v2 + 0.5 * p.inertia(i) * w2;
  }
  return e;
}

namespace {

//! The scene used to read a cached bed: the paper scene with room above the box (the check
//! in read_bed_csv is on centres; a settled bed can reach above the nominal top).
Scene reading_scene(const Scene& s) {
  Scene r = s;
  r.domain.max[1] = std::max(r.domain.max[1], 10.0);
  return r;
}

void write_info(const std::string& path, const SettleInfo& info, NormalLaw law, int n) {
  std::ofstream out(path);
  out << "{\"law\": \"" << to_string(law) << "\", \"particles\": " << n << ", \"settle_time_s\": " << info.sim_time
      << ", \"energy_J\": " << info.energy << ", \"threshold_J\": " << info.threshold
      << ", \"at_rest\": " << (info.at_rest ? "true" : "false") << ", \"wall_seconds\": " << info.wall_seconds
      << ", \"started_from\": \"" << (info.start_path.empty() ? "make_initial_bed(paper scene)" : info.start_path)
      << "\"}\n";
}

bool read_info(const std::string& path, SettleInfo& info) {
  std::ifstream in(path);
  if (!in) return false;
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string t = ss.str();
  auto number = [&](const std::string& key) {
    const auto p = t.find("\"" + key + "\": ");
    return p == std::string::npos ? 0.0 : std::atof(t.c_str() + p + key.size() + 4);
  };
  info.sim_time = number("settle_time_s");
  info.energy = number("energy_J");
  info.threshold = number("threshold_J");
  info.at_rest = t.find("\"at_rest\": true") != std::string::npos;
  return true;
}

}  // namespace

HostParticles settled_paper_bed(NormalLaw law, const std::string& cache_dir, SettleInfo* info_out, std::ostream* log) {
  const Scene scene = paper_scene(law);
  const std::string key = fnv1a_hex(std::string(paper_scene_text()));
  const std::string base = cache_dir + "/settled_paper_" + to_string(law) + "_" + key;
  SettleInfo info;
  info.path = base + ".csv";
  if (std::filesystem::exists(info.path)) {
    info.from_cache = true;
    read_info(base + ".json", info);
    HostParticles p = read_bed_csv(info.path, reading_scene(scene));
    if (info_out) *info_out = info;
    return p;
  }

  std::filesystem::create_directories(cache_dir);
  // Hooke: from the generated (loose) bed. Hertz: from the settled Hooke bed, because pouring
  // the loose bed under Hertz at dt = 1e-5 trips the engine's stability guard (overlap above
  // 0.25 r_ij during the first impacts, t = 0.28 s); re-settling a packed bed does not.
  HostParticles start;
  if (law == NormalLaw::hooke) {
    start = make_initial_bed(scene).particles;
  } else {
    SettleInfo hooke;
    start = settled_paper_bed(NormalLaw::hooke, cache_dir, &hooke, log);
    info.start_path = hooke.path;
  }
  const EngineConfig config = make_engine_config(scene, measure_bed(reading_scene(scene), start));
  const auto t0 = std::chrono::steady_clock::now();
  using Exec = Kokkos::DefaultHostExecutionSpace;
  Simulation<Exec> sim(config, start);
  sim.set_bar_moving(false);
  double mass = 0, rmax = 0;
  for (int i = 0; i < start.size(); ++i) {
    mass += start.mass(i);
    rmax = std::max(rmax, start.radius(i));
  }
  const double g = std::sqrt(scene.gravity[0] * scene.gravity[0] + scene.gravity[1] * scene.gravity[1] +
                             scene.gravity[2] * scene.gravity[2]);
  info.threshold = 1e-6 * mass * g * rmax;
  const auto total = static_cast<std::int64_t>(std::llround(scene.time.settle / config.dt));
  const auto chunk = static_cast<std::int64_t>(std::llround(0.01 / config.dt));
  std::int64_t done = 0;
  int quiet = 0;
  if (log)
    *log << "settling the paper bed (" << to_string(law) << ", " << start.size() << " particles, up to "
         << scene.time.settle << " s) into " << info.path << " ..." << std::endl;
  while (done < total) {
    const std::int64_t n = std::min(chunk, total - done);
    sim.advance(n);
    done += n;
    info.energy = kinetic_energy(sim.host_state());
    quiet = info.energy < info.threshold ? quiet + 1 : 0;
    if (log && done % (10 * chunk) == 0)
      *log << "  t = " << sim.time() << " s, kinetic energy " << info.energy << " J" << std::endl;
    if (quiet >= 2) {
      info.at_rest = true;
      break;
    }
  }
  info.sim_time = sim.time();
  info.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const HostParticles settled = sim.host_state();
  const std::string tmp = info.path + ".tmp";
  write_bed_csv(tmp, settled);
  std::filesystem::rename(tmp, info.path);
  write_info(base + ".json", info, law, settled.size());
  if (log)
    *log << "settled: t = " << info.sim_time << " s, energy " << info.energy << " J (threshold " << info.threshold
         << " J), " << info.wall_seconds << " s of wall time" << std::endl;
  // Read it back, so that a first run and a cached run start from the same bits.
  HostParticles p = read_bed_csv(info.path, reading_scene(scene));
  if (info_out) *info_out = info;
  return p;
}

Workload make_workload(NormalLaw law, int replicas, const std::string& cache_dir, std::ostream* log) {
  Workload w;
  w.replicas = replicas;
  const Scene base = paper_scene(law);
  const HostParticles settled = settled_paper_bed(law, cache_dir, &w.settle, log);
  w.scene = replicated_scene(base, replicas);
  w.bed = replicas == 1 ? settled : replicate_bed(settled, base, replicas);
  w.config = make_engine_config(w.scene, measure_bed(w.scene, w.bed));
  return w;
}

void start_kokkos(int threads, int& argc, char** argv) {
  enable_flush_to_zero();
  setenv("OMP_PROC_BIND", "false", 0);
  std::vector<char*> args(argv, argv + argc);
  std::string flag;
  if (threads > 0) {
    flag = "--kokkos-threads=" + std::to_string(threads);
    args.push_back(flag.data());
  }
  int n = static_cast<int>(args.size());
  args.push_back(nullptr);
  Kokkos::initialize(n, args.data());
}

namespace {

std::int64_t status_field(const char* name) {
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::string key = std::string(name) + ":";
  while (std::getline(in, line)) {
    if (line.compare(0, key.size(), key) == 0) return std::atoll(line.c_str() + key.size()) * 1024;  // kB
  }
  return -1;
}

// Allocation accounting.
std::int64_t g_live = 0;
std::unordered_map<const void*, std::pair<std::string, std::uint64_t>>* g_allocs = nullptr;

void on_alloc(const Kokkos::Tools::SpaceHandle, const char* label, const void* ptr, const uint64_t size) {
  g_live += static_cast<std::int64_t>(size);
  (*g_allocs)[ptr] = {label, size};
}
void on_dealloc(const Kokkos::Tools::SpaceHandle, const char*, const void* ptr, const uint64_t size) {
  const auto it = g_allocs->find(ptr);
  if (it != g_allocs->end()) {
    g_live -= static_cast<std::int64_t>(size);
    g_allocs->erase(it);
  }
}

// Kernel timers.
using Clock = std::chrono::steady_clock;
std::map<std::string, KernelTime>* g_kernels = nullptr;
std::vector<std::string>* g_names = nullptr;            // id -> name
std::map<std::string, std::uint64_t>* g_ids = nullptr;  // name -> id
std::vector<Clock::time_point>* g_open = nullptr;       // start times, a stack
Clock::time_point g_copy_start;
bool g_copy_open = false;

void on_begin(const char* name, const uint32_t, uint64_t* id) {
  // A kernel inside a deep copy (Kokkos's parallel host copy) is listed apart, so that the
  // copy's time is not counted twice.
  const std::string n = g_copy_open ? std::string("[in deep_copy] ") + name : std::string(name);
  auto it = g_ids->find(n);
  if (it == g_ids->end()) {
    it = g_ids->emplace(n, g_names->size()).first;
    g_names->push_back(n);
  }
  *id = it->second;
  g_open->push_back(Clock::now());
}
void on_end(uint64_t id) {
  const auto t1 = Clock::now();
  const auto t0 = g_open->back();
  g_open->pop_back();
  KernelTime& k = (*g_kernels)[(*g_names)[id]];
  k.calls += 1;
  k.seconds += std::chrono::duration<double>(t1 - t0).count();
}
void on_begin_copy(Kokkos::Tools::SpaceHandle, const char*, const void*, Kokkos::Tools::SpaceHandle, const char*,
                   const void*, uint64_t) {
  g_copy_start = Clock::now();
  g_copy_open = true;
}
void on_end_copy() {
  g_copy_open = false;
  KernelTime& k = (*g_kernels)["Kokkos::deep_copy"];
  k.calls += 1;
  k.seconds += std::chrono::duration<double>(Clock::now() - g_copy_start).count();
}

}  // namespace

std::int64_t rss_bytes() { return status_field("VmRSS"); }
std::int64_t peak_rss_bytes() { return status_field("VmHWM"); }

void track_allocations(bool on) {
  namespace E = Kokkos::Tools::Experimental;
  if (on) {
    if (!g_allocs) g_allocs = new std::unordered_map<const void*, std::pair<std::string, std::uint64_t>>();
    E::set_allocate_data_callback(on_alloc);
    E::set_deallocate_data_callback(on_dealloc);
  } else {
    E::set_allocate_data_callback(nullptr);
    E::set_deallocate_data_callback(nullptr);
  }
}

std::int64_t live_view_bytes() { return g_live; }

std::map<std::string, std::int64_t> live_view_bytes_by_label() {
  std::map<std::string, std::int64_t> out;
  if (g_allocs)
    for (const auto& [ptr, entry] : *g_allocs) out[entry.first] += static_cast<std::int64_t>(entry.second);
  return out;
}

void kernel_timers(bool on) {
  namespace E = Kokkos::Tools::Experimental;
  if (!g_kernels) {
    g_kernels = new std::map<std::string, KernelTime>();
    g_names = new std::vector<std::string>();
    g_ids = new std::map<std::string, std::uint64_t>();
    g_open = new std::vector<Clock::time_point>();
  }
  E::set_begin_parallel_for_callback(on ? on_begin : nullptr);
  E::set_end_parallel_for_callback(on ? on_end : nullptr);
  E::set_begin_parallel_reduce_callback(on ? on_begin : nullptr);
  E::set_end_parallel_reduce_callback(on ? on_end : nullptr);
  E::set_begin_parallel_scan_callback(on ? on_begin : nullptr);
  E::set_end_parallel_scan_callback(on ? on_end : nullptr);
  E::set_begin_deep_copy_callback(on ? on_begin_copy : nullptr);
  E::set_end_deep_copy_callback(on ? on_end_copy : nullptr);
}

void reset_kernel_timers() {
  if (g_kernels) g_kernels->clear();
}

std::map<std::string, KernelTime> kernel_times() {
  return g_kernels ? *g_kernels : std::map<std::string, KernelTime>{};
}

}  // namespace granmix::perf
