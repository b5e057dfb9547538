#pragma once
//! Shared pieces of the granmix benchmarks: the settled paper bed (settled once, cached as CSV
//! under the build folder), its replication along z into a wider box, Kokkos start-up, memory
//! accounting through the Kokkos Tools allocation hooks, and per-kernel timers through the
//! Kokkos Tools kernel hooks.
#include <scene/bed.hpp>
#include <scene/engine_config.hpp>
#include <scene/scene.hpp>

#include <granmix/simulation.hpp>

#include <cstdint>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace granmix::perf {

//! The built-in paper scene (apps/scenes/paper.toml) with the given normal law.
Scene paper_scene(NormalLaw law);

//! The paper scene widened along z to hold `replicas` copies of the paper box side by side
//! (domain z extent times replicas). The z walls stay at the outer faces only; the bar spans the
//! full z extent of the domain (as in the paper scene), so every copy is stirred by the same bar.
Scene replicated_scene(const Scene& base, int replicas);

//! `replicas` copies of bed, copy k shifted by k times the base domain's z extent;
//! gid of copy k, particle i = k * N + gid(i).
HostParticles replicate_bed(const HostParticles& bed, const Scene& base, int replicas);

//! Where the settled beds are cached (the build folder's perf-cache unless overridden).
std::string default_cache_dir();

struct SettleInfo {
  std::string path;         //!< the CSV file
  bool from_cache = false;  //!< read back rather than settled now
  double sim_time = 0;      //!< simulated settling time [s]
  double energy = 0;        //!< kinetic + rotational energy at the end [J]
  double threshold = 0;     //!< the at-rest threshold [J]
  bool at_rest = false;
  double wall_seconds = 0;  //!< time spent settling now (0 if from the cache)
  std::string start_path;   //!< the bed the settling started from (empty: the generated bed)
};

//! The paper bed settled under gravity with the bar at rest (Hooke: from make_initial_bed of the
//! paper scene; Hertz: from the settled Hooke bed, see bench_common.cpp), for up to time.settle (2 s) or until the
//! kinetic energy stays below 1e-6 M |g| r_max at two checks 0.01 s apart (the rule of granmix run). Settled once per
//! law and per text of paper.toml, then read from cache_dir/settled_paper_<law>_<hash>.csv.
HostParticles settled_paper_bed(NormalLaw law, const std::string& cache_dir, SettleInfo* info, std::ostream* log);

//! Everything a benchmark run needs: scene (replicated), bed (replicated, settled), config.
struct Workload {
  Scene scene;
  HostParticles bed;
  EngineConfig config;
  SettleInfo settle;
  int replicas = 1;
};
Workload make_workload(NormalLaw law, int replicas, const std::string& cache_dir, std::ostream* log);

double kinetic_energy(const HostParticles& p);  //!< translational + rotational [J]

//! Starts Kokkos (flush-to-zero first, OMP_PROC_BIND=false unless set) with `threads` OpenMP
//! threads (0: Kokkos's default). Returns the argc/argv Kokkos left over.
void start_kokkos(int threads, int& argc, char** argv);

//! Resident set size and its high-water mark of this process [bytes] (/proc/self/status).
std::int64_t rss_bytes();
std::int64_t peak_rss_bytes();

//! Live bytes of Kokkos View allocations, from the Kokkos Tools allocation hooks.
//! Turned on by track_allocations(true); off, the hooks are removed.
void track_allocations(bool on);
std::int64_t live_view_bytes();
//! Live bytes by label (only while tracking).
std::map<std::string, std::int64_t> live_view_bytes_by_label();

//! Per-kernel wall time through the Kokkos Tools kernel hooks (parallel_for/reduce/scan and
//! deep_copy). Host backends run kernels synchronously, so begin..end is the kernel's time.
struct KernelTime {
  std::int64_t calls = 0;
  double seconds = 0;
};
void kernel_timers(bool on);
void reset_kernel_timers();
std::map<std::string, KernelTime> kernel_times();

//! The FNV-1a hash of a text, as 16 hex digits (cache keys).
std::string fnv1a_hex(const std::string& text);

}  // namespace granmix::perf
