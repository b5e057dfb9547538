#!/bin/sh
# The first session's set of measurements in one go (perf/results/2026-12-13/HISTORY.md, "2026-12-13:
# how these figures were produced"; builds nothing; about 10 minutes on 2 cores). The current
# figures and their commands: perf/RESULTS.md, "Current figures".
#   perf/run_all.sh [BUILD] [OUT]      defaults: build-perf, BUILD/perf-results/<UTC date-time>
# Writes: meta.txt (date, machine, git state, load), race_r1.*, race_r10.*, scaling.*,
# kernel_timers.txt, kernels_t1.*, kernels_t2.*, kernels.md, profile_{hooke,hertz}.txt.
# Set PROFILE_BUILD to a build with -g (see profile.sh) for source-line attribution.
set -eu
BUILD=${1:-build-perf}
OUT=${2:-$BUILD/perf-results/$(date -u +%Y%m%dT%H%M%SZ)}
mkdir -p "$OUT"
HERE=$(dirname "$0")
{
  echo "date: $(date -u '+%Y-%m-%d %H:%M:%S UTC')"
  echo "cpu: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores"
  echo "git: $(git -C "$HERE/.." rev-parse HEAD) ($(git -C "$HERE/.." log -1 --format=%s))"
  echo "uncommitted engine files (git status --short kernels include src/simulation.cpp):"
  git -C "$HERE/.." status --short kernels include src/simulation.cpp | sed 's/^/  /'
  echo "lammps: $(/usr/bin/lmp -h | sed -n 's/^Large-scale Atomic\/Molecular Massively Parallel Simulator - //p' | head -1)"
  echo "compiler: $(c++ --version | head -1); flags: $(sed -n 's/^CMAKE_CXX_FLAGS_RELEASE:STRING=//p' "$BUILD/CMakeCache.txt") -march=native -ffp-contract=off"
  echo "load at start: $(cat /proc/loadavg)"
} > "$OUT/meta.txt"
cat "$OUT/meta.txt"
step() { echo "== $* (load $(cut -d' ' -f1-3 /proc/loadavg), $(date -u +%H:%M:%S))"; }

step race 1.6k
python3 "$HERE/race.py" --build "$BUILD" --runs 5 --steps 2000 --warmup 500 --replicas 1 --json "$OUT/race_r1.json" > "$OUT/race_r1.txt"
tail -9 "$OUT/race_r1.txt"
step race 16k
python3 "$HERE/race.py" --build "$BUILD" --runs 3 --steps 500 --warmup 100 --replicas 10 --json "$OUT/race_r10.json" > "$OUT/race_r10.txt"
tail -9 "$OUT/race_r10.txt"
step scaling
python3 "$HERE/scaling.py" --build "$BUILD" --runs 5 --json "$OUT/scaling.json" > "$OUT/scaling.txt"
sed -n '/^scaling:/,$p' "$OUT/scaling.txt"
step kernel timers
for law in hooke hertz; do
  for r in "1 2000 300" "10 500 100" "100 100 30"; do
    set -- $r
    echo "\$ $BUILD/perf/granmix_bench_scene --law $law --n-replicas $1 --backend serial --steps $2 --warmup $3 --kernel-timers --format table"
    "$BUILD/perf/granmix_bench_scene" --law $law --n-replicas $1 --backend serial --steps $2 --warmup $3 --kernel-timers --format table
  done
done > "$OUT/kernel_timers.txt" 2>&1
step kernels 1 thread
"$BUILD/perf/granmix_bench_kernels" --threads=1 --benchmark_min_time=0.1 --benchmark_repetitions=3 \
  --benchmark_report_aggregates_only=true --benchmark_out="$OUT/kernels_t1.json" --benchmark_out_format=json > "$OUT/kernels_t1.txt" 2>&1
step kernels 2 threads
"$BUILD/perf/granmix_bench_kernels" --threads=2 --backends=openmp --benchmark_min_time=0.1 --benchmark_repetitions=3 \
  --benchmark_report_aggregates_only=true --benchmark_out="$OUT/kernels_t2.json" --benchmark_out_format=json > "$OUT/kernels_t2.txt" 2>&1
python3 "$HERE/kernels_table.py" "$OUT/kernels_t1.json" "$OUT/kernels_t2.json" > "$OUT/kernels.md"
cat "$OUT/kernels.md"
step profile
for law in hooke hertz; do
  PROFILE_OUT="$OUT/profile" sh "$HERE/profile.sh" "${PROFILE_BUILD:-$BUILD}" $law 1 3000 > "$OUT/profile_$law.txt" 2>&1
done
step done
echo "results in $OUT"
