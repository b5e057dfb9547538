#!/usr/bin/env bash
# 2026-12-23 (late): storage order and the cell grid, counted, not timed (the paper study ran
# beside it on both cores, nice 19): the owner-partner distance of the contact list for each
# storage order at 1.6k and 160k, and the engine's View memory at 16k and 1.6M. The timings in
# these files were taken under that load and are not figures. Run from the repository root
# with the Release build in build/.
set -euo pipefail
out=perf/results/2026-12-23b
for r in 1 100; do
  for o in kept cells morton hilbert; do
    nice -n 10 build/perf/granmix_bench_scene --backend serial --n-replicas $r --warmup 200 --steps 100 --order $o \
      > $out/r${r}_$o.json
  done
done
for r in 10 1000; do
  nice -n 10 /usr/bin/time -v build/perf/granmix_bench_scene --backend serial --n-replicas $r --warmup 20 --steps 20 \
    --order cells > $out/mem_r$r.json 2> /tmp/mem_r$r.err
done
grep -E 'Maximum resident|Elapsed' /tmp/mem_r1000.err > $out/mem_r1000.time.txt
