#!/usr/bin/env bash
# The main job as README command 1 runs it (built-in scene: settle + 40 s of stirring), 2 threads:
# old (1a5a616's granmix in $OLDRUN) and new (build/) interleaved, twice, outputs compared bitwise
# after each round. With a DURATION [s] argument, that much stirring instead (a shortened job).
#   OLDRUN=/tmp/oldrun bash perf/results/2026-12-17/main_job_full.sh > perf/results/2026-12-17/main_job_full.txt
set -u
cd "$(dirname "$0")/../../.."
duration=()
[ $# -ge 1 ] && duration=(--set "time.duration=$1")
echo "== $(date -u), load $(cut -d' ' -f1-3 /proc/loadavg), new $(git rev-parse --short HEAD)"
for round in 1 2; do
  for b in old new; do
    exe=build/apps/granmix; [ $b = old ] && exe=$OLDRUN/granmix
    rm -f /tmp/mj_$b.h5 /tmp/mj_$b.checkpoint.h5 /tmp/mj_$b.xdmf
    /usr/bin/time -f "$b round $round: %e s wall, %U s user" $exe run -q --threads 2 "${duration[@]}" -o /tmp/mj_$b.h5 >/dev/null
  done
  /usr/bin/python3 perf/same_output.py /tmp/mj_old.h5 /tmp/mj_new.h5
done
echo "== end $(date -u), load $(cut -d' ' -f1-3 /proc/loadavg)"
