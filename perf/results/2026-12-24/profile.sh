#!/usr/bin/env bash
# Where the time goes at 1.6k, 160k and 1.6M (Serial, per kernel), and where the second thread's
# goes at 1.6k and 16k (OpenMP 1 and 2 threads, per kernel, interleaved), with the guest's steal
# time (/proc/stat: time the hypervisor ran something else on our vCPUs) over each run. Run from
# the repository root on a quiet machine, after `bash perf/speed_at_scale.sh`: 
#   bash perf/results/2026-12-24/profile.sh > perf/results/2026-12-24/profile.txt
set -euo pipefail
bench=${BUILD:-build}/perf/granmix_bench_scene
# Sum of the steal column (8th value of the "cpu" line) in clock ticks.
steal() { awk '/^cpu /{print $9}' /proc/stat; }
ticks=$(getconf CLK_TCK)
run() {
  local s0 s1 t0 t1
  s0=$(steal); t0=$(date +%s.%N)
  "$bench" "$@" --format table --kernel-timers
  s1=$(steal); t1=$(date +%s.%N)
  echo "steal over the run: $(( s1 - s0 )) ticks of 1/$ticks s in $(echo "$t1 - $t0" | bc) s wall (both vCPUs together)"
  echo
}
echo "== Serial, per kernel"
for rs in "1 3000" "100 100" "1000 20"; do
  set -- $rs
  echo "-- Serial, $1 replica(s), $2 steps"
  run --backend serial --n-replicas "$1" --steps "$2" --warmup 10
done
echo "== OpenMP, 1 and 2 threads, per kernel, three rounds"
for round in 1 2 3; do
  for rs in "1 3000" "10 500"; do
    set -- $rs
    for t in 1 2; do
      echo "-- round $round, OpenMP x $t, $1 replica(s), $2 steps"
      OMP_PROC_BIND=false run --backend openmp --threads "$t" --n-replicas "$1" --steps "$2" --warmup 300
    done
  done
done
