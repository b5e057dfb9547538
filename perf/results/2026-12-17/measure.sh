#!/usr/bin/env bash
# Speed step 2, third part (perf/results/2026-12-17/HISTORY.md, "2026-12-17: components side
# by side, a sort without allocations, velocity Verlet"): particle vectors
# with their components side by side, the sort through one scratch buffer, and velocity Verlet
# beside Gear-6; all in one go. OLD: the benchmark binary of the commit before (1a5a616) as
# $OLD/granmix_bench_scene; NEW: build/. Each line of the summary is wall and CPU time per
# particle-step of the median segment (the machine was shared: CPU time is the figure to read).
#   OLD=/tmp/old bash perf/results/2026-12-17/measure.sh
set -u
cd "$(dirname "$0")/../../.."
out=perf/results/2026-12-17
export GRANMIX_PERF_CACHE=${GRANMIX_PERF_CACHE:-/tmp/bc}
new=build/perf/granmix_bench_scene
# The median segment's wall and CPU time per particle-step (N particles, S steps per segment).
seg() {
  awk -v tag="$1" -v n="$2" -v s="$3" '/segment/ {for (i = 1; i <= NF; i++) {if ($i == "in") w = $(i + 1); if ($i == "(cpu") c = $(i + 1)};
    printf "%s wall %.4f cpu %.4f\n", tag, w / (n * s) * 1e6, c / (n * s) * 1e6}' | sort -k5 -n | sed -n 2p
}
run() {  # tag replicas steps warmup binary args...
  local tag=$1 r=$2 s=$3 w=$4 b=$5; shift 5
  "$b" --cache-dir "$GRANMIX_PERF_CACHE" --n-replicas "$r" --steps "$s" --warmup "$w" --repeat 3 --format table "$@" 2>&1 | seg "$tag" $((1600 * r)) "$s"
}
{
echo "== $(date -u), load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "== old (1a5a616) / new, Serial, Hooke, interleaved, 3 rounds: 1.6k and 160k"
for round in 1 2 3; do
  run "1.6k old r$round" 1 3000 300 "$OLD/granmix_bench_scene" --backend serial
  run "1.6k new r$round" 1 3000 300 "$new" --backend serial
  run "160k old r$round" 100 50 10 "$OLD/granmix_bench_scene" --backend serial
  run "160k new r$round" 100 50 10 "$new" --backend serial
done
echo "== Gear-6 / Verlet (new), Serial, Hooke, interleaved, 3 rounds: 1.6k and 160k"
for round in 1 2 3; do
  for sch in gear6 verlet; do
    run "1.6k $sch r$round" 1 3000 300 "$new" --backend serial --scheme $sch
    run "160k $sch r$round" 100 50 10 "$new" --backend serial --scheme $sch
  done
done
echo "== 2 threads (OMP_PROC_BIND=false), 1.6k, new, Gear-6 / Verlet, 3 rounds"
for round in 1 2 3; do
  for sch in gear6 verlet; do
    OMP_PROC_BIND=false run "1.6k openmp x2 $sch r$round" 1 3000 300 "$new" --backend openmp --threads 2 --scheme $sch
  done
done
echo "== per kernel, Serial (one run each; ns per particle-step)"
for b in "$OLD/granmix_bench_scene" "$new"; do
  for r in 1 100; do
    s=$(( r == 1 ? 3000 : 50 ))
    echo "-- $b, $((1600 * r)) particles"
    "$b" --cache-dir "$GRANMIX_PERF_CACHE" --backend serial --n-replicas $r --steps $s --warmup 10 --repeat 1 --kernel-timers --format table 2>&1 |
      grep -E "segment|memory|Contacts |GearCorrectPredict|BuildNeighbors::fill|Permute|outside"
  done
done
for r in 1 100; do
  s=$(( r == 1 ? 3000 : 50 ))
  echo "-- $new --scheme verlet, $((1600 * r)) particles"
  "$new" --cache-dir "$GRANMIX_PERF_CACHE" --backend serial --scheme verlet --n-replicas $r --steps $s --warmup 10 --repeat 1 --kernel-timers --format table 2>&1 |
    grep -E "segment|Contacts |VerletFinishStart|outside"
done
echo "== end $(date -u), load $(cut -d' ' -f1-3 /proc/loadavg)"
} > $out/bench.txt 2>&1
/usr/bin/python3 perf/race.py --build build --runs 3 --steps 2000 --warmup 500 --replicas 1 --json $out/race_r1.json > $out/race_r1.txt 2>&1
