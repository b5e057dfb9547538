#!/usr/bin/env bash
# E5 of perf/RESULTS.md: per kernel on one core (1.6k, 160k, 1.6M), and the in-order step on one
# core (one group) against the two launches, 3 interleaved rounds at 1.6k and 160k. Run from the
# repository root with the Release build in build/, nothing else on the machine.
set -euo pipefail
bench=build/perf/granmix_bench_scene
out=perf/results/2026-12-24/flatten
{
  date -u
  git rev-parse HEAD
  uptime
  for rs in "1 3000" "100 100" "1000 20"; do
    set -- $rs
    "$bench" --backend serial --n-replicas "$1" --steps "$2" --warmup 10 --format table --kernel-timers
  done
} > "$out/kernels.txt"
rm -f "$out/one_core.jsonl"
for round in 1 2 3; do
  for rs in "1 3000" "100 100"; do
    set -- $rs
    "$bench" --backend openmp --threads 1 --step launches --n-replicas "$1" --steps "$2" --warmup 30 --format json \
      >> "$out/one_core.jsonl"
    "$bench" --backend openmp --threads 1 --step in-order --groups 1 --n-replicas "$1" --steps "$2" --warmup 30 \
      --format json >> "$out/one_core.jsonl"
  done
done
/usr/bin/python3 perf/summarize_jsonl.py "$out/one_core.jsonl" --by particles,step,groups > "$out/one_core.md"
