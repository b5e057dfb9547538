#!/bin/bash
# The figures and numbers of REPORT.md, from the study folder that
#   build/apps/granmix study apps/studies/paper.toml --jobs 2 --threads-per-job 1 \
#       --set time.duration=10 -o perf/paper-study/run
# wrote (the folder itself is not committed: 12 runs of 10 s are about 100 MB of HDF5).
#   bash perf/paper-study/earlier-10s/make_figures.sh [STUDY_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
R=${1:-perf/paper-study/run}
P=perf/paper-study/earlier-10s
mkdir -p $P/figures
cp "$R"/figures/*.png "$R"/figures/*.md "$R"/figures/*.csv $P/figures/
cp "$R"/summary.csv $P/summary.csv
/usr/bin/python3 $P/compare.py "$R" > $P/numbers.txt
echo "wrote $P/figures/, $P/summary.csv, $P/numbers.txt"
