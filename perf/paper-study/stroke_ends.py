#!/usr/bin/python3
"""P_B with and without the stroke ends for the settings of Young's modulus (and of density),
from the runs' full outputs: does the modulus change P_B through the wedge at the stroke ends
(the rigid bar squeezes a chain of particles against the end wall; a stiffer contact pushes
back harder), or through the whole stroke?

    /usr/bin/python3 perf/paper-study/stroke_ends.py [STUDY_DIR] [GRANMIX] [H]

`granmix analyze --exclude-stroke-ends H` (H = 1 s by default: [t_k - H, t_k + H] left out
around each stroke end t_k = 10 k s, 19 % of [0, 100] s) on a copy of each member's output
runs/NAME.h5 (the full rows: the results copies hold every 0.05 s only, too coarse for the
spikes at the stroke ends); the outputs stay as the runs wrote them. STUDY_DIR defaults to
perf/paper-study/study, GRANMIX to build/apps/granmix. Writes perf/paper-study/stroke_ends.md."""
import math
import pathlib
import shutil
import subprocess
import sys
import tempfile

import h5py
import numpy as np

study = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "perf/paper-study/study")
granmix = sys.argv[2] if len(sys.argv) > 2 else "build/apps/granmix"
half_width = float(sys.argv[3]) if len(sys.argv) > 3 else 1.0
SETTINGS = [("E_6e06", "E = 0.6e7 Pa"), ("mu_0.5", "E = 1e7 Pa (the base run)"), ("E_1.4e07", "E = 1.4e7 Pa"),
            ("rho_500.0", "density 500 kg/m³"), ("rho_900.0", "density 900 kg/m³")]


def with_and_without(path):
    """(P_B, P_B without the stroke ends) [cm/s] of one run's output, analysed on a copy."""
    with tempfile.TemporaryDirectory() as tmp:
        copy = pathlib.Path(tmp) / "run.h5"
        shutil.copy(path, copy)
        subprocess.run([granmix, "analyze", str(copy), "--exclude-stroke-ends", str(half_width)], check=True,
                       stdout=subprocess.DEVNULL)
        with h5py.File(copy, "r") as f:
            s = f["summary"].attrs
            return 100 * float(s["P_B_with_stroke_ends"]), 100 * float(s["P_B_without_stroke_ends"])


def mean_sem(values):
    v = np.array(values)
    sem = v.std(ddof=1) / math.sqrt(len(v)) if len(v) > 1 else float("nan")
    return v.mean(), sem


def show(mean, sem):
    return f"{mean:.3f} ± {sem:.3f}" if math.isfinite(sem) else f"{mean:.3f}"


lines = [f"# P_B with and without the stroke ends (±{half_width:g} s around each)", "",
         f"Made by `perf/paper-study/stroke_ends.py` from the members' full outputs (`granmix analyze "
         f"--exclude-stroke-ends {half_width:g}` on copies); mean ± standard error over the members.", "",
         "| setting | members | P_B [cm/s] | P_B without the stroke ends [cm/s] | without / with |", "|---|---|---|---|---|"]
results = {}
for setting, label in SETTINGS:
    runs = sorted(study.glob(f"runs/{setting}_m[0-9].h5"))
    if not runs:
        lines.append(f"| {label} | 0 | – | – | – |")
        continue
    pairs = [with_and_without(r) for r in runs]
    full, cut = mean_sem([a for a, _ in pairs]), mean_sem([b for _, b in pairs])
    results[setting] = (full, cut, len(runs))
    lines.append(f"| {label} | {len(runs)} | {show(*full)} | {show(*cut)} | {cut[0] / full[0]:.3f} |")


def change(a, b):
    """(b - a) / a in % with its first-order error, from two (mean, sem) pairs."""
    r = b[0] / a[0] - 1
    e = (b[0] / a[0]) * math.hypot(a[1] / a[0], b[1] / b[0])
    return f"{100 * r:+.1f} ± {100 * e:.1f} %" if math.isfinite(e) else f"{100 * r:+.1f} %"


for low, high, what in (("E_6e06", "E_1.4e07", "E from 0.6e7 to 1.4e7 Pa"),
                        ("rho_500.0", "rho_900.0", "density from 500 to 900 kg/m³")):
    if low in results and high in results:
        lines += ["", f"{what}: P_B {change(results[low][0], results[high][0])}, without the stroke ends "
                      f"{change(results[low][1], results[high][1])}."]
(pathlib.Path("perf/paper-study") / "stroke_ends.md").write_text("\n".join(lines) + "\n")
print("\n".join(lines))
