// granmix_bench_analysis: Google Benchmark micro-benchmarks of the per-row analysis on the host,
// each measure alone, on a snapshot of the settled paper bed (N = 1.6k) and its replicas along z
// (16k, 160k): what one /timeseries row costs beside the engine's steps.
//
//   granmix_bench_analysis [Google Benchmark flags]
//
// The argument of every benchmark is the replica count (1, 10, 100 -> N = 1600, 16000, 160000).
// The snapshot is the settled Hooke bed of bench_common.hpp (settled once and cached), as a run
// records it (rows by id), with the analysis parameters of its replicated scene.
//   Pi                the paper's mixing parameter (local mean velocity within R_V)
//   SegregationY      <Y> of the classes and H_PB
//   Lacey             Lacey's index (by volume, the default cells and classes)
//   NearestNeighbour  the nearest-neighbour index (12 neighbours)
//   DoucetRadius      Doucet's radius correlation
//   DoucetPosition    Doucet's correlation with the t = 0 positions (the bed itself here)
//   AnalyzeState      the whole row: every measure above
// Each reports per_particle = wall time / (iterations N).
#include "common/bench_common.hpp"

#include <analysis/doucet.hpp>
#include <analysis/lacey.hpp>
#include <analysis/mixing.hpp>
#include <analysis/nearest_neighbour.hpp>
#include <analysis/state.hpp>
#include <io/snapshot.hpp>

#include <benchmark/benchmark.h>

#include <iostream>
#include <map>
#include <memory>

namespace {

using namespace granmix;
using namespace granmix::perf;

//! A replicated bed's snapshot and its analysis parameters (made once per replica count).
struct Setup {
  Snapshot snap;
  analysis::AnalysisParams params;
  analysis::PositionReference reference;
  std::vector<analysis::SizeClass> classes;
};

const Setup& setup(int replicas) {
  static std::map<int, std::unique_ptr<Setup>> made;
  auto& s = made[replicas];
  if (!s) {
    const Workload w = make_workload(NormalLaw::hooke, replicas, default_cache_dir(), &std::cerr);
    s = std::make_unique<Setup>();
    s->snap = make_snapshot(0, w.bed);
    s->params = analysis::analysis_params(w.scene, s->snap.r);
    s->reference = analysis::make_position_reference(s->snap.x, s->snap.id);
    s->classes = analysis::size_classes(
        s->snap.r, s->params.classes,
        analysis::radius_classes(s->params.radius_min, s->params.radius_max, s->params.class_fraction));
  }
  return *s;
}

void finish(benchmark::State& st, const Setup& s) {
  st.counters["N"] = static_cast<double>(s.snap.size());
  st.counters["per_particle"] = benchmark::Counter(static_cast<double>(st.iterations()) * s.snap.size(),
                                                   benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_Pi(benchmark::State& st) {
  const Setup& s = setup(static_cast<int>(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(analysis::mixing_parameters(s.snap.x, s.snap.v, s.params.rv));
  finish(st, s);
}

void BM_SegregationY(benchmark::State& st) {
  const Setup& s = setup(static_cast<int>(st.range(0)));
  analysis::AnalysisParams p = s.params;
  p.lacey = p.nearest_neighbour = p.doucet = false;
  // Pi's cost is the benchmark above; a tiny R_V leaves it the grid and the sums.
  p.rv = 1e-9;
  for (auto _ : st) benchmark::DoNotOptimize(analysis::analyze_state(s.snap.x, s.snap.v, s.snap.r, s.snap.id, p));
  finish(st, s);
}

void BM_Lacey(benchmark::State& st) {
  const Setup& s = setup(static_cast<int>(st.range(0)));
  for (auto _ : st)
    benchmark::DoNotOptimize(analysis::lacey_index(s.snap.x, s.snap.r, s.snap.id, s.classes, s.params.lacey_params));
  finish(st, s);
}

void BM_NearestNeighbour(benchmark::State& st) {
  const Setup& s = setup(static_cast<int>(st.range(0)));
  for (auto _ : st)
    benchmark::DoNotOptimize(analysis::nearest_neighbour_index(s.snap.x, s.snap.id, s.classes, s.params.neighbours));
  finish(st, s);
}

void BM_DoucetRadius(benchmark::State& st) {
  const Setup& s = setup(static_cast<int>(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(analysis::doucet_radius(s.snap.x, s.snap.r, s.snap.id));
  finish(st, s);
}

void BM_DoucetPosition(benchmark::State& st) {
  const Setup& s = setup(static_cast<int>(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(analysis::doucet_position(s.snap.x, s.snap.id, s.reference));
  finish(st, s);
}

void BM_AnalyzeState(benchmark::State& st) {
  const Setup& s = setup(static_cast<int>(st.range(0)));
  for (auto _ : st)
    benchmark::DoNotOptimize(analysis::analyze_state(s.snap.x, s.snap.v, s.snap.r, s.snap.id, s.params, &s.reference));
  finish(st, s);
}

}  // namespace

int main(int argc, char** argv) {
  int kargc = 1;
  char* kargv[] = {argv[0], nullptr};
  start_kokkos(1, kargc, kargv);  // the bed's settling (once, then cached) runs on the engine
  {
    for (const auto& [name, fn] :
         std::vector<std::pair<const char*, void (*)(benchmark::State&)>>{{"Pi", BM_Pi},
                                                                          {"SegregationY", BM_SegregationY},
                                                                          {"Lacey", BM_Lacey},
                                                                          {"NearestNeighbour", BM_NearestNeighbour},
                                                                          {"DoucetRadius", BM_DoucetRadius},
                                                                          {"DoucetPosition", BM_DoucetPosition},
                                                                          {"AnalyzeState", BM_AnalyzeState}})
      benchmark::RegisterBenchmark(name, fn)
          ->Arg(1)
          ->Arg(10)
          ->Arg(100)
          ->ArgName("replicas")
          ->UseRealTime()
          ->Unit(benchmark::kMicrosecond);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::AddCustomContext("granmix.bed", "settled paper bed (Hooke), replicated along z, as a snapshot");
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
  }
  Kokkos::finalize();
  return 0;
}
