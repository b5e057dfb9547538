#!/usr/bin/env bash
# The F commands of perf/RESULTS.md (2026-12-24, late morning): the per-row analysis against the
# previous build's, 3 interleaved rounds (F5), then the speed-at-scale parts steps (F1), race
# (F2) and cli (F3), then the main job twice with the previous build's binary interleaved (F4).
# Run from the repository root with the Release build in build/, nothing else on the machine:
#   OLD_BUILD=/path/to/the/previous/build bash perf/results/2026-12-24/host_side/measure.sh
set -euo pipefail
out=perf/results/2026-12-24/host_side
: "${OLD_BUILD:?OLD_BUILD=the build folder of the previous commit (apps/granmix, perf/granmix_bench_analysis)}"
{
  date -u
  git rev-parse HEAD
  uptime
} > "$out/meta_measure.txt"
rm -f "$out"/analysis_*.json
for round in 1 2 3; do
  for which in old new; do
    exe=$([ $which = new ] && echo build || echo "$OLD_BUILD")/perf/granmix_bench_analysis
    GRANMIX_PERF_CACHE=build/perf-cache "$exe" --benchmark_filter='(Pi|SegregationY|NearestNeighbour|AnalyzeState)/replicas:(1|10)/' \
      --benchmark_min_time=0.3 --benchmark_format=json > "$out/analysis_${which}_$round.json" 2>/dev/null
  done
done
bash perf/speed_at_scale.sh "$out" steps race cli
OLD="$OLD_BUILD/apps/granmix" MAIN_ROUNDS=2 bash perf/speed_at_scale.sh "$out/main" main
date -u >> "$out/meta_measure.txt"
uptime >> "$out/meta_measure.txt"
