#!/usr/bin/env bash
# The main job, shortened (settle 2 s + 4 s of stirring, 2 threads): old (1a5a616's granmix in
# $OLDRUN) and new (build/) interleaved, twice, outputs compared bitwise after each round.
#   OLDRUN=/tmp/oldrun bash perf/results/2026-12-17/main_job.sh > perf/results/2026-12-17/main_job.txt
set -u
cd "$(dirname "$0")/../../.."
echo "== $(date -u), load $(cut -d' ' -f1-3 /proc/loadavg)"
for round in 1 2; do
  for b in old new; do
    exe=build/apps/granmix; [ $b = old ] && exe=$OLDRUN/granmix
    rm -f /tmp/mj4_$b.h5 /tmp/mj4_$b.checkpoint.h5
    /usr/bin/time -f "$b round $round: %e s wall, %U s user" $exe run -q --threads 2 --set time.duration=4 -o /tmp/mj4_$b.h5 >/dev/null
  done
  /usr/bin/python3 perf/same_output.py /tmp/mj4_old.h5 /tmp/mj4_new.h5
done
echo "== end $(date -u), load $(cut -d' ' -f1-3 /proc/loadavg)"
