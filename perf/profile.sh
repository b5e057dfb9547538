#!/bin/sh
# Profile of the whole-scene benchmark: per-kernel times (Kokkos Tools hooks, in
# granmix_bench_scene --kernel-timers) and a sampling profile (perf record, cpu-clock, user
# space). Builds nothing; for source-line attribution point BUILD at a build made with
#   cmake -S . -B build-perf-g -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS="-g -fno-omit-frame-pointer"
# (same optimisation as Release, plus debug info).
#   perf/profile.sh [BUILD] [LAW] [REPLICAS] [STEPS]
set -eu
BUILD=${1:-build-perf}
LAW=${2:-hooke}
REPLICAS=${3:-1}
STEPS=${4:-3000}
EXE=$BUILD/perf/granmix_bench_scene
OUT=${PROFILE_OUT:-$BUILD/perf-profile}
mkdir -p "$OUT"
echo "date: $(date -u '+%Y-%m-%d %H:%M:%S UTC'); load: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "== kernel timers: $EXE --law $LAW --n-replicas $REPLICAS --backend serial --steps $STEPS --warmup 200 --kernel-timers --format table"
"$EXE" --law "$LAW" --n-replicas "$REPLICAS" --backend serial --steps "$STEPS" --warmup 200 --kernel-timers --format table
echo "== perf record -e cpu-clock -F 4000 (serial backend)"
perf record -q -e cpu-clock -F 4000 -o "$OUT/perf-$LAW-$REPLICAS.data" -- \
  "$EXE" --law "$LAW" --n-replicas "$REPLICAS" --backend serial --steps "$STEPS" --warmup 200 > /dev/null
perf report -i "$OUT/perf-$LAW-$REPLICAS.data" --stdio --no-children --sort symbol 2>/dev/null \
  | grep -v '^#' | grep -v '^$' | head -15 | cut -c1-160
echo "== hottest source lines of ComputeForces (needs -g)"
perf annotate -i "$OUT/perf-$LAW-$REPLICAS.data" --stdio -l \
  "granmix::ComputeForces<Kokkos::Serial, granmix::$(echo "$LAW" | sed 's/^h/H/')Normal, true>::operator()" 2>/dev/null \
  | grep -E '^\s+[0-9]+\.[0-9]+ +[a-z_/.]+:[0-9]+' | sort -rn | head -25 || true
