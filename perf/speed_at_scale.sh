#!/usr/bin/env bash
# The figures of the speed-at-scale targets (perf/RESULTS.md, "Current figures"), in one go, on
# a quiet machine: nothing else may run (no build, no test, no study: check `uptime` first), as
# this 2-vCPU guest drifts 10-50 % between hours and every ratio below is taken within one
# interleaved series. Builds nothing: the README's Release build in BUILD.
#
#   bash perf/speed_at_scale.sh [OUT] [PART ...]
#
# OUT defaults to perf/results/<UTC date>; PARTs (default: all but main): scaling, race, cli,
# orders, threads, steps, main. Approximate wall time on the 2-vCPU guest: scaling 15 min, race 20 min,
# cli 10 min, orders 10 min, threads 5 min, steps 10 min, main 50 min (OLD=old/build/apps/granmix: the main job
# twice, MAIN_ROUNDS=2, with the old binary interleaved, then perf/same_output.py on each pair).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
OUT=${1:-perf/results/$(date -u +%F)}
shift || true
parts=("$@")
[ ${#parts[@]} -gt 0 ] || parts=(scaling race cli orders threads steps)
py=/usr/bin/python3
bench="$BUILD/perf/granmix_bench_scene"
mkdir -p "$OUT"
want() { local p; for p in "${parts[@]}"; do [ "$p" = "$1" ] && return 0; done; return 1; }

{
  date -u
  uname -r
  lscpu | grep -E '^(Model name|CPU family|Model|CPU\(s\)|L[123])' || true
  grep -o -w -E 'avx512f|avx2' /proc/cpuinfo | sort -u | tr '\n' ' '
  echo
  git rev-parse HEAD
  git status --short | head -5
  uptime
} > "$OUT/meta.txt"

# Time per particle-step from 1.6k to 1.6M, Serial and OpenMP at 1 and 2 threads, both laws.
if want scaling; then
  $py perf/scaling.py --build "$BUILD" --runs 3 --replicas 1,10,100,1000 --json "$OUT/scaling.json" \
    > "$OUT/scaling.txt"
fi

# granmix / LAMMPS, one core each, the bench's loop against LAMMPS's Loop time.
if want race; then
  $py perf/race.py --build "$BUILD" --runs 3 --steps 2000 --warmup 500 --replicas 1 --json "$OUT/race_r1.json" \
    > "$OUT/race_r1.txt"
  $py perf/race.py --build "$BUILD" --runs 3 --steps 500 --warmup 100 --replicas 10 --json "$OUT/race_r10.json" \
    > "$OUT/race_r10.txt"
  $py perf/race.py --build "$BUILD" --runs 3 --steps 100 --warmup 30 --replicas 100 --json "$OUT/race_r100.json" \
    > "$OUT/race_r100.txt"
fi

# The same as whole processes (start-up cancels in the difference of a short and a long run).
if want cli; then
  $py perf/cli_race.py --build "$BUILD" --runs 5 --laws hooke,hertz --json "$OUT/cli_race_r1.json" \
    > "$OUT/cli_race_r1.txt"
  $py perf/cli_race.py --build "$BUILD" --runs 3 --short 200 --long 1200 --replicas 100 --laws hooke \
    --json "$OUT/cli_race_r100.json" > "$OUT/cli_race_r100.txt"
fi

# Storage orders at 160k and 1.6M, interleaved (Serial, Hooke).
if want orders; then
  for round in 1 2 3; do
    for r in 100 1000; do
      steps=$([ "$r" = 100 ] && echo 100 || echo 20)
      for o in cells morton hilbert; do
        "$bench" --backend serial --n-replicas $r --steps $steps --warmup 10 --order $o --format json \
          >> "$OUT/orders.jsonl"
      done
    done
  done
  $py perf/summarize_jsonl.py "$OUT/orders.jsonl" --by particles,order > "$OUT/orders.md"
fi

# Two threads against one, interleaved with its control, 1.6k and 16k (both laws).
if want threads; then
  for round in 1 2 3 4 5; do
    for r in 1 10; do
      steps=$([ $r = 1 ] && echo 3000 || echo 500)
      for law in hooke hertz; do
        for t in 1 2; do
          OMP_PROC_BIND=false "$bench" --backend openmp --threads $t --n-replicas $r --steps $steps --warmup 300 \
            --law $law --format json >> "$OUT/threads.jsonl"
        done
      done
    done
  done
  $py perf/summarize_jsonl.py "$OUT/threads.jsonl" --by particles,law --pairs threads > "$OUT/threads.md"
fi

# The step on 2 threads, in-order against the two launches, with the 1-thread control (which
# runs the launches), interleaved, 1.6k to 1.6M.
if want steps; then
  bench_step() {
    OMP_PROC_BIND=false "$bench" --backend openmp --threads "$1" --step "$2" --n-replicas "$3" --steps "$4" \
      --warmup "$5" --law "$6" --format json >> "$OUT/steps.jsonl"
  }
  for round in 1 2 3 4 5; do
    for r in 1 10; do
      steps=$([ $r = 1 ] && echo 3000 || echo 500)
      for law in hooke hertz; do
        bench_step 1 launches $r $steps 300 $law
        bench_step 2 launches $r $steps 300 $law
        bench_step 2 in-order $r $steps 300 $law
      done
    done
  done
  for round in 1 2 3; do
    for r in 100 1000; do
      steps=$([ $r = 100 ] && echo 100 || echo 20)
      bench_step 1 launches $r $steps 10 hooke
      bench_step 2 launches $r $steps 10 hooke
      bench_step 2 in-order $r $steps 10 hooke
    done
  done
  $py perf/summarize_jsonl.py "$OUT/steps.jsonl" --by particles,law,threads,step --control threads=1 \
    --same particles,law > "$OUT/steps.md"
fi

# The main job (README command 1) on 2 threads, twice, the old binary interleaved.
if want main; then
  : "${OLD:?OLD=path/to/the old granmix binary}"
  work=$(mktemp -d)
  for round in $(seq 1 "${MAIN_ROUNDS:-2}"); do
    for which in new old; do
      exe=$([ $which = new ] && echo "$BUILD/apps/granmix" || echo "$OLD")
      /usr/bin/time -f "$which round $round: %e s wall, %U s user" "$exe" run -q --threads 2 -o "$work/$which.h5" \
        2>> "$OUT/main_job.txt"
    done
    $py perf/same_output.py "$work/old.h5" "$work/new.h5" >> "$OUT/main_job.txt"
  done
  rm -rf "$work"
fi
echo "wrote $OUT (meta.txt and one file per part)"
