// granmix_bench_kernels: Google Benchmark micro-benchmarks, one per engine kernel, on the
// settled paper bed (N = 1.6k) and its replicas along z (16k, 160k).
//
//   granmix_bench_kernels [--threads=T] [--laws=hooke] [Google Benchmark flags]
//
// The argument of every benchmark is the replica count (1, 10, 100 -> N = 1600, 16000, 160000).
// The state is that of the whole-scene benchmark: the settled Hooke bed, 100 steps of the
// stirred run on the engine (so storage is cell-sorted and the Gear derivatives are live), then
// copied to each backend. Serial benchmarks run one thread; OpenMP benchmarks run the pool
// started with --threads (default 1). Each reports per_particle = wall time / (iterations N).
//
// Kernels: BinParticles (count, scan, fill, order), PermuteParticles (all 17 fields by the cell
// order), BuildNeighbors (count + fill, rows sorted by gid), RemapHistory (old list -> new list),
// ComputeForces (everything: gravity, pairs, 5 planes, bar; Hooke and Hertz), ContactForces
// (pairs only: no wall candidates), Walls (planes + bar only: every neighbor row empty),
// GearPredict, GearCorrect, GearCorrectPredict (the corrector and next prediction from
// stored forces), GatherCorrectPredict (the same with the force gather inside: what the step
// loop runs after the contacts), and Rebuild (the engine's whole rebuild sequence: bin,
// permute, bin, build, remap, wall candidates).
// First: the kernels' templates call simd::select/any/sqrt by qualified name, so the xsimd
// overloads must be declared before them.
#if __has_include(<xsimd/xsimd.hpp>)
#include "common/xsimd_pack.hpp"
#define GRANMIX_BENCH_XSIMD 1
#endif
#include "common/bench_common.hpp"

#include <kernels/bin_particles.hpp>
#include <kernels/build_neighbors.hpp>
#include <kernels/build_wall_list.hpp>
#include <kernels/compute_forces.hpp>
#include <kernels/gear_correct.hpp>
#include <kernels/gear_predict.hpp>
#include <kernels/permute_particles.hpp>
#include <kernels/remap_history.hpp>

#include <benchmark/benchmark.h>

#include <cstring>
#include <iostream>
#include <map>
#include <memory>

namespace {

using namespace granmix;
using namespace granmix::perf;

//! The engine state after a short stirred run, on the host (storage order as the engine left it).
struct HostSetup {
  HostParticles state;
  EngineConfig config;
  ForceParams params;
  real rmax = 0;
};

std::map<int, std::unique_ptr<HostSetup>>& host_setups() {
  static std::map<int, std::unique_ptr<HostSetup>> m;
  return m;
}

const HostSetup& host_setup(int replicas) {
  auto& slot = host_setups()[replicas];
  if (!slot) {
    Workload w = make_workload(NormalLaw::hooke, replicas, default_cache_dir(), &std::cerr);
    Simulation<Kokkos::Serial> sim(w.config, w.bed);
    sim.reset_clock(0);
    sim.set_bar_moving(true);
    sim.advance(100);
    auto s = std::make_unique<HostSetup>();
    s->state = sim.host_state();
    s->config = w.config;
    s->params.particle = w.config.particle;
    s->params.wall = w.config.wall;
    s->params.gravity = w.config.gravity;
    s->params.dt = w.config.dt;
    s->params.planes = w.config.planes;
    s->params.bar = sim.bar_state(sim.time());
    for (int i = 0; i < s->state.size(); ++i) s->rmax = std::max(s->rmax, s->state.radius(i));
    slot = std::move(s);
  }
  return *slot;
}

template <class Exec>
struct Fixture {
  using mem = typename Exec::memory_space;
  Exec space;
  int n = 0;
  ParticleStore<mem> state;       //!< positions for binning, neighbors, forces (never integrated)
  ParticleStore<mem> gear_state;  //!< integrated by the Gear benchmarks
  CellGrid grid;
  CellList<mem> cells;
  NeighborList<mem> list, list2, empty;
  VecView<mem> force, torque, x_at_build;
  WallList<mem> walls, no_walls;
  Kokkos::View<int*, mem> perm, identity;
  DeviceGuard<mem> guard;
  GearFactors gear;
  ForceParams params;

  const HostSetup* host = nullptr;

  //! Fresh Gear state and full forces, before each Gear benchmark (not timed).
  void reset_gear() {
    gear_state = copy_store<mem>(host->state);
    compute_forces<Exec, HookeNormal>(space, state, list, walls, force, torque, guard, params);
    space.fence();
  }

  explicit Fixture(const HostSetup& h) : host(&h) {
    n = h.state.size();
    state = copy_store<mem>(h.state);
    gear_state = copy_store<mem>(h.state);
    params = h.params;
    grid = CellGrid::covering(h.config.grid_lo, h.config.grid_hi, 2 * h.rmax + h.config.skin,
                              CellGrid::engine_max_cells(h.state.size()));
    bin_particles(space, cells, grid, state.x, n);
    perm = Kokkos::View<int*, mem>("perm", n);
    Kokkos::deep_copy(perm, Kokkos::subview(cells.particles, std::make_pair(0, n)));
    identity = Kokkos::View<int*, mem>("identity", n);
    const auto id = identity;
    Kokkos::parallel_for(
        Kokkos::RangePolicy<Exec>(space, 0, n), KOKKOS_LAMBDA(const int i) { id(i) = i; });
    force = VecView<mem>("force", n);
    build_wall_list(space, walls, state.x, state.radius, params.planes, params.bar, h.config.has_bar, h.config.skin, n);
    no_walls.row_start = Kokkos::View<int*, mem>("no_walls_row_start", n + 1);
    torque = VecView<mem>("torque", n);
    x_at_build = VecView<mem>("x_at_build", n);
    Kokkos::deep_copy(x_at_build, state.x);
    // The stability guard as Simulation sets it up (limits and record).
    guard = DeviceGuard<mem>::make(guard_limits(h.config));
    gear = GearFactors::make(h.config.dt, GearSecondOrder6::velocity_forces(), GearFirstOrder6::standard());
    list.skin = list2.skin = h.config.skin;
    build_neighbors(space, list, cells, state.x, state.radius, state.mass, state.gid, n);
    HistoryCarry<mem> none;
    remap_history(space, none, list, identity, n);
    // Fill the contact history (as after a step), so that the remap carries real values.
    compute_forces<Exec, HookeNormal>(space, state, list, walls, force, torque, guard, params);
    build_neighbors(space, list2, cells, state.x, state.radius, state.mass, state.gid, n);
    // The same particles with no contacts: forces from gravity, planes and bar only.
    empty = list;
    empty.row_start = Kokkos::View<int*, mem>("empty_row_start", n + 1);
    empty.rev_start = Kokkos::View<int*, mem>("empty_rev_start", n + 1);
    empty.contacts = 0;
    space.fence();
  }
};

//! Fixtures per backend and replica count, made on first use (outside the timed loops);
//! main clears them before Kokkos::finalize.
template <class Exec>
std::map<int, std::unique_ptr<Fixture<Exec>>>& fixtures() {
  static std::map<int, std::unique_ptr<Fixture<Exec>>> m;
  return m;
}

template <class Exec>
Fixture<Exec>& fixture(int replicas) {
  auto& slot = fixtures<Exec>()[replicas];
  if (!slot) slot = std::make_unique<Fixture<Exec>>(host_setup(replicas));
  return *slot;
}

template <class Exec>
void finish(benchmark::State& st, const Fixture<Exec>& f) {
  st.counters["N"] = f.n;
  // Wall time per iteration and particle (printed as a time: "per_particle=120ns").
  st.counters["per_particle"] =
      benchmark::Counter(f.n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  st.counters["threads"] = std::is_same_v<Exec, Kokkos::Serial> ? 1 : Exec().concurrency();
}

template <class Exec>
void BM_BinParticles(benchmark::State& st) {
  auto& f = fixture<Exec>(static_cast<int>(st.range(0)));
  for (auto _ : st) {
    bin_particles(f.space, f.cells, f.grid, f.state.x, f.n);
    f.space.fence();
  }
  finish(st, f);
}

template <class Exec>
void BM_PermuteParticles(benchmark::State& st) {
  auto& f = fixture<Exec>(static_cast<int>(st.range(0)));
  // Permuting a copy: the fixture's own state keeps its order.
  auto s = copy_store<typename Exec::memory_space>(f.state);
  Kokkos::View<real*, typename Exec::memory_space> scratch;
  for (auto _ : st) {
    permute_particles(f.space, s, f.perm, scratch);
    f.space.fence();
  }
  finish(st, f);
}

template <class Exec>
void BM_BuildNeighbors(benchmark::State& st) {
  auto& f = fixture<Exec>(static_cast<int>(st.range(0)));
  for (auto _ : st) {
    build_neighbors(f.space, f.list2, f.cells, f.state.x, f.state.radius, f.state.mass, f.state.gid, f.n);
    f.space.fence();
  }
  st.counters["capacity"] = f.list2.capacity;
  finish(st, f);
}

template <class Exec>
void BM_RemapHistory(benchmark::State& st) {
  auto& f = fixture<Exec>(static_cast<int>(st.range(0)));
  HistoryCarry<typename Exec::memory_space> carry;
  keep_history(f.space, f.list, carry, f.n);
  for (auto _ : st) {
    remap_history(f.space, carry, f.list2, f.identity, f.n);
    f.space.fence();
  }
  finish(st, f);
}

template <class Exec, class Normal>
void BM_ComputeForces(benchmark::State& st) {
  auto& f = fixture<Exec>(static_cast<int>(st.range(0)));
  for (auto _ : st) {
    compute_forces<Exec, Normal>(f.space, f.state, f.list, f.walls, f.force, f.torque, f.guard, f.params);
    f.space.fence();
  }
  finish(st, f);
}

template <class Exec, class Normal>
void BM_ContactForces(benchmark::State& st) {
  auto& f = fixture<Exec>(static_cast<int>(st.range(0)));
  for (auto _ : st) {
    compute_forces<Exec, Normal>(f.space, f.state, f.list, f.no_walls, f.force, f.torque, f.guard, f.params);
    f.space.fence();
  }
  finish(st, f);
}

//! The batched contact kernel alone, with pack R (the build's SIMD width, or double: width 1).
template <class Exec, class Normal, class R>
void BM_ContactBatches(benchmark::State& st) {
  auto& f = fixture<Exec>(static_cast<int>(st.range(0)));
  auto list = f.list;
  for (auto _ : st) {
    contact_forces<Exec, Normal, R>(f.space, f.state.x, f.state.v, f.state.w, f.state.radius, f.state.gid, list,
                                    f.guard, f.params.particle, f.params.dt);
    f.space.fence();
  }
  finish(st, f);
}

template <class Exec, class Normal>
void BM_Walls(benchmark::State& st) {
  auto& f = fixture<Exec>(static_cast<int>(st.range(0)));
  for (auto _ : st) {
    compute_forces<Exec, Normal>(f.space, f.state, f.empty, f.walls, f.force, f.torque, f.guard, f.params);
    f.space.fence();
  }
  finish(st, f);
}

template <class Exec>
void BM_GearPredict(benchmark::State& st) {
  auto& f = fixture<Exec>(static_cast<int>(st.range(0)));
  f.reset_gear();
  for (auto _ : st) benchmark::DoNotOptimize(gear_predict(f.space, f.gear_state, f.x_at_build, f.gear));
  finish(st, f);
}

template <class Exec>
void BM_GearCorrect(benchmark::State& st) {
  auto& f = fixture<Exec>(static_cast<int>(st.range(0)));
  f.reset_gear();
  for (auto _ : st) {
    gear_correct(f.space, f.gear_state, f.force, f.torque, f.guard, f.gear);
    f.space.fence();
  }
  finish(st, f);
}

template <class Exec>
void BM_GearCorrectPredict(benchmark::State& st) {
  auto& f = fixture<Exec>(static_cast<int>(st.range(0)));
  f.reset_gear();
  for (auto _ : st)
    benchmark::DoNotOptimize(
        gear_correct_predict(f.space, f.gear_state, f.force, f.torque, f.x_at_build, f.guard, f.gear));
  finish(st, f);
}

template <class Exec>
void BM_GatherCorrectPredict(benchmark::State& st) {
  auto& f = fixture<Exec>(static_cast<int>(st.range(0)));
  f.reset_gear();
  const auto forces = force_gather<Exec>(f.state, f.list, f.walls, f.force, f.torque, f.params);
  for (auto _ : st)
    benchmark::DoNotOptimize(gear_correct_predict(f.space, f.gear_state, forces, f.x_at_build, f.guard, f.gear));
  finish(st, f);
}

//! The engine's rebuild sequence (Simulation::rebuild) on a copy of the state.
template <class Exec>
void BM_Rebuild(benchmark::State& st) {
  using mem = typename Exec::memory_space;
  auto& f = fixture<Exec>(static_cast<int>(st.range(0)));
  auto s = copy_store<mem>(f.state);
  CellList<mem> cells;
  NeighborList<mem> a = f.list;
  HistoryCarry<mem> carry;
  WallList<mem> walls;
  Kokkos::View<int*, mem> old_row("old_row", f.n);
  VecView<mem> xb("x_at_build", f.n);
  Kokkos::View<real*, mem> scratch;
  for (auto _ : st) {
    keep_history(f.space, a, carry, f.n);
    bin_particles(f.space, cells, f.grid, s.x, f.n);
    Kokkos::deep_copy(f.space, old_row, Kokkos::subview(cells.particles, std::make_pair(0, f.n)));
    permute_particles(f.space, s, old_row, scratch);
    bin_particles(f.space, cells, f.grid, s.x, f.n);
    build_neighbors(f.space, a, cells, s.x, s.radius, s.mass, s.gid, f.n);
    remap_history(f.space, carry, a, old_row, f.n);
    build_wall_list(f.space, walls, s.x, s.radius, f.params.planes, f.params.bar, f.host->config.has_bar,
                    f.host->config.skin, f.n);
    Kokkos::deep_copy(f.space, xb, s.x);
    f.space.fence();
  }
  finish(st, f);
}

template <class Exec>
void register_all(const std::string& backend, bool hertz) {
  auto add = [&](const std::string& name, void (*fn)(benchmark::State&)) {
    benchmark::RegisterBenchmark((name + "/" + backend).c_str(), fn)
        ->Arg(1)
        ->Arg(10)
        ->Arg(100)
        ->ArgName("replicas")
        ->UseRealTime()
        ->Unit(benchmark::kMicrosecond);
  };
  add("BinParticles", BM_BinParticles<Exec>);
  add("PermuteParticles", BM_PermuteParticles<Exec>);
  add("BuildNeighbors", BM_BuildNeighbors<Exec>);
  add("RemapHistory", BM_RemapHistory<Exec>);
  add("Rebuild", BM_Rebuild<Exec>);
  add("ComputeForces_hooke", BM_ComputeForces<Exec, HookeNormal>);
  add("ContactForces_hooke", BM_ContactForces<Exec, HookeNormal>);
  add("Walls_hooke", BM_Walls<Exec, HookeNormal>);
  add("ContactBatches_hooke_simd", BM_ContactBatches<Exec, HookeNormal, simd::PackFor<Exec>>);
  add("ContactBatches_hooke_width1", BM_ContactBatches<Exec, HookeNormal, double>);
#ifdef GRANMIX_BENCH_XSIMD
  add("ContactBatches_hooke_xsimd", BM_ContactBatches<Exec, HookeNormal, simd::XsimdPack>);
#endif
  if (hertz) {
    add("ComputeForces_hertz", BM_ComputeForces<Exec, HertzNormal>);
    add("ContactForces_hertz", BM_ContactForces<Exec, HertzNormal>);
    add("Walls_hertz", BM_Walls<Exec, HertzNormal>);
    add("ContactBatches_hertz_simd", BM_ContactBatches<Exec, HertzNormal, simd::PackFor<Exec>>);
    add("ContactBatches_hertz_width1", BM_ContactBatches<Exec, HertzNormal, double>);
#ifdef GRANMIX_BENCH_XSIMD
    add("ContactBatches_hertz_xsimd", BM_ContactBatches<Exec, HertzNormal, simd::XsimdPack>);
#endif
  }
  add("GearPredict", BM_GearPredict<Exec>);
  add("GearCorrect", BM_GearCorrect<Exec>);
  add("GearCorrectPredict", BM_GearCorrectPredict<Exec>);
  add("GatherCorrectPredict", BM_GatherCorrectPredict<Exec>);
}

}  // namespace

int main(int argc, char** argv) {
  int threads = 1;
  bool hertz = true;
  std::string backends = "serial,openmp";
  std::vector<char*> rest;
  for (int a = 0; a < argc; ++a) {
    if (std::strncmp(argv[a], "--threads=", 10) == 0)
      threads = std::atoi(argv[a] + 10);
    else if (std::strcmp(argv[a], "--no-hertz") == 0)
      hertz = false;
    else if (std::strncmp(argv[a], "--backends=", 11) == 0)
      backends = argv[a] + 11;
    else
      rest.push_back(argv[a]);
  }
  int kargc = 1;
  char* kargv[] = {argv[0], nullptr};
  start_kokkos(threads, kargc, kargv);
  {
    if (backends.find("serial") != std::string::npos) register_all<Kokkos::Serial>("serial", hertz);
#ifdef KOKKOS_ENABLE_OPENMP
    if (backends.find("openmp") != std::string::npos)
      register_all<Kokkos::OpenMP>("openmp" + std::to_string(Kokkos::OpenMP().concurrency()), hertz);
#endif
    int bargc = static_cast<int>(rest.size());
    rest.push_back(nullptr);
    benchmark::Initialize(&bargc, rest.data());
    if (benchmark::ReportUnrecognizedArguments(bargc, rest.data())) return 1;
    benchmark::AddCustomContext("granmix.bed", "settled paper bed (Hooke), replicated along z; 100 stirred steps");
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    fixtures<Kokkos::Serial>().clear();
#ifdef KOKKOS_ENABLE_OPENMP
    fixtures<Kokkos::OpenMP>().clear();
#endif
    host_setups().clear();
  }
  Kokkos::finalize();
  return 0;
}
