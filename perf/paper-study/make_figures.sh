#!/bin/bash
# The figures and numbers of REPORT.md from the study folder perf/paper-study/run.
# Every run of this study stopped early (the engine's stability guard, see REPORT.md), so the
# study's own figures (run/figures/, finished runs only) are empty; these are drawn with
# `granmix plot` from each run's output, finished (run/runs/NAME.h5) or stopped part way
# (run/.partial/NAME/NAME.h5), and compare.py recomputes P_B over the common window.
set -euo pipefail
cd "$(dirname "$0")/../.."
G=build/apps/granmix
R=perf/paper-study/run
P=perf/paper-study
out() { if [[ -f $R/runs/$1.h5 ]]; then echo "$R/runs/$1.h5"; else echo "$R/.partial/$1/$1.h5"; fi; }
tmp=$(mktemp -d)
$G plot "$(out mu_0.5)" -o "$tmp/fig2" --times 0 5 10
cp "$tmp/fig2/particles_mu_0.5.png" $P/fig2_particles_mu_0.5.png
$G plot "$(out mu_0.2)" "$(out mu_1.0)" -o "$tmp/fig4"
cp "$tmp/fig4/pi.png" $P/fig4_pi_mu.png
cp "$tmp/fig4/Y.png" $P/fig5_Y_mu.png
$G plot "$(out rho_500.0)" "$(out rho_900.0)" -o "$tmp/fig7"
cp "$tmp/fig7/Y.png" $P/fig7_Y_density.png
cp "$tmp/fig7/pi.png" $P/fig7_pi_density.png
$G plot "$(out mu_0.5)" "$(out law_hertz_0.5)" "$(out mu_0.8)" "$(out law_hertz_0.8)" -o "$tmp/fig8"
cp "$tmp/fig8/pi.png" $P/fig8_pi_law.png
cp "$tmp/fig8/Y.png" $P/fig8_Y_law.png
$G plot "$(out E_6e06)" "$(out mu_0.5)" "$(out E_1.4e07)" -o "$tmp/figE"
cp "$tmp/figE/pi.png" $P/figE_pi_youngs_modulus.png
/usr/bin/python3 $P/compare.py $R --figure $P/fig6_PB_mu.png > $P/numbers.txt
cp $R/summary.csv $P/summary.csv
rm -rf "$tmp"
echo "wrote $P/*.png, $P/numbers.txt, $P/summary.csv"
