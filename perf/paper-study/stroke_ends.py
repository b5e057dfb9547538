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
import pathlib
import sys

from study_outputs import analysed_copy, mean_sem, member_outputs, relative_change, show_mean_sem

study = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "perf/paper-study/study")
granmix = sys.argv[2] if len(sys.argv) > 2 else "build/apps/granmix"
half_width = float(sys.argv[3]) if len(sys.argv) > 3 else 1.0
SETTINGS = [("E_6e06", "E = 0.6e7 Pa"), ("mu_0.5", "E = 1e7 Pa (the base run)"), ("E_1.4e07", "E = 1.4e7 Pa"),
            ("rho_500.0", "density 500 kg/m³"), ("rho_900.0", "density 900 kg/m³")]


def with_and_without(path):
    """(P_B, P_B without the stroke ends) [cm/s] of one run's output, analysed on a copy."""
    with analysed_copy(path, granmix, "--exclude-stroke-ends", str(half_width)) as f:
        s = f["summary"].attrs
        return 100 * float(s["P_B_with_stroke_ends"]), 100 * float(s["P_B_without_stroke_ends"])


lines = [f"# P_B with and without the stroke ends (±{half_width:g} s around each)", "",
         f"Made by `perf/paper-study/stroke_ends.py` from the members' full outputs (`granmix analyze "
         f"--exclude-stroke-ends {half_width:g}` on copies); mean ± standard error over the members.", "",
         "| setting | members | P_B [cm/s] | P_B without the stroke ends [cm/s] | without / with |", "|---|---|---|---|---|"]
results = {}
for setting, label in SETTINGS:
    runs = member_outputs(study, setting)
    if not runs:
        lines.append(f"| {label} | 0 | – | – | – |")
        continue
    pairs = [with_and_without(r) for r in runs]
    full, cut = mean_sem([a for a, _ in pairs]), mean_sem([b for _, b in pairs])
    results[setting] = (full, cut, len(runs))
    lines.append(f"| {label} | {len(runs)} | {show_mean_sem(*full)} | {show_mean_sem(*cut)} | {cut[0] / full[0]:.3f} |")


for low, high, what in (("E_6e06", "E_1.4e07", "E from 0.6e7 to 1.4e7 Pa"),
                        ("rho_500.0", "rho_900.0", "density from 500 to 900 kg/m³")):
    if low in results and high in results:
        lines += ["", f"{what}: P_B {relative_change(results[low][0], results[high][0])}, without the stroke ends "
                      f"{relative_change(results[low][1], results[high][1])}."]
(pathlib.Path("perf/paper-study") / "stroke_ends.md").write_text("\n".join(lines) + "\n")
print("\n".join(lines))
