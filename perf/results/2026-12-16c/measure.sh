#!/usr/bin/env bash
# Speed step 2, second part: the measurements of perf/results/2026-12-16c/HISTORY.md
# ("2026-12-16 night: batched walls, two launches per step, xsimd measured"), on a quiet machine, in one go. OLD: benchmark binaries of the commit before
# (9673de0) in $OLD; OLDRUN: the granmix binary of the analysis branch (17e8d77: the kernels
# of 9673de0, the analysis columns of this tree, so whole output files compare); STATIC:
# this step's kernels with the static schedule (c3dd35c) in $STATIC; NEW: build/.
#   OLD=/tmp/main0 OLDRUN=/tmp/oldrun STATIC=/tmp/static bash perf/results/2026-12-16c/measure.sh
set -u
cd "$(dirname "$0")/../../.."
out=perf/results/2026-12-16c
export GRANMIX_PERF_CACHE=${GRANMIX_PERF_CACHE:-/tmp/bc}
new=build/perf/granmix_bench_scene
bench() { "$@" --cache-dir "$GRANMIX_PERF_CACHE" --format table 2>&1 | grep -E "median|^  granmix::|outside|memory"; }
{
echo "== whole scene, Serial, 1.6k, per kernel: old / new interleaved, 3 rounds ($(date -u), load $(cut -d' ' -f1-3 /proc/loadavg))"
for round in 1 2 3; do
  for b in "$OLD/granmix_bench_scene" "$new"; do
    echo "-- $b round $round"; bench "$b" --backend serial --steps 5000 --warmup 500 --repeat 3 --kernel-timers
  done
done
echo "== OpenMP 1 and 2 threads, 1.6k and 16k: old / static / new interleaved, 3 rounds"
for round in 1 2 3; do
  for r in 1 10; do
    steps=$(( r == 1 ? 5000 : 500 ))
    for t in 1 2; do
      for b in "$OLD/granmix_bench_scene" "$STATIC/granmix_bench_scene" "$new"; do
        echo "-- $b replicas $r threads $t round $round"; bench "$b" --backend openmp --threads $t --n-replicas $r --steps $steps --warmup 200 --repeat 3
      done
    done
  done
done
echo "== 160k, Serial, per kernel: old / new"
for b in "$OLD/granmix_bench_scene" "$new"; do
  echo "-- $b"; bench "$b" --backend serial --n-replicas 100 --steps 50 --warmup 10 --repeat 3 --kernel-timers
done
echo "== contact kernel: std::experimental::simd, xsimd 8.1, width 1 (Google Benchmark medians of 5)"
build/perf/granmix_bench_kernels --benchmark_filter='(ContactBatches_(hooke|hertz)_(simd|xsimd|width1)|GatherCorrectPredict|GearCorrectPredict|Walls_hooke|ContactForces_hooke|ComputeForces_hooke)/serial/replicas:(1|100)/' \
  --benchmark_repetitions=5 --benchmark_report_aggregates_only=true 2>&1 | grep median
} > $out/bench.txt 2>&1
/usr/bin/python3 perf/race.py --build build --runs 5 --steps 2000 --warmup 500 --replicas 1 --json $out/race_r1.json > $out/race_r1.txt 2>&1
/usr/bin/python3 perf/race.py --build build --runs 3 --steps 500 --warmup 100 --replicas 10 --json $out/race_r10.json > $out/race_r10.txt 2>&1
{
echo "== the main job, shortened (settle 2 s + 4 s stirring, 2 threads): old / new interleaved, twice"
for round in 1 2; do
  for b in old new; do
    exe=build/apps/granmix; [ $b = old ] && exe=$OLDRUN/granmix
    rm -f /tmp/mj_$b.h5 /tmp/mj_$b.checkpoint.h5
    /usr/bin/time -f "$b round $round: %e s wall, %U s user" $exe run -q --threads 2 --set time.duration=4 -o /tmp/mj_$b.h5 >/dev/null
  done
  /usr/bin/python3 perf/same_output.py /tmp/mj_old.h5 /tmp/mj_new.h5
done
} > $out/main_job.txt 2>&1
echo done
