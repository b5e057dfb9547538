#!/usr/bin/python3
"""The field's mixing indices (Lacey, nearest-neighbour, Doucet) for the paper's runs at
mu = 0.2 and 1.0 and Hooke against Hertz (mu = 0.8, and 0.5 when its runs exist), beside their P_B, from the runs' snapshots
(one a second: `granmix analyze` computes the indices per snapshot into /analysis), and Lacey's
dependence on its sample cell for the settled bed and after 100 s.

    /usr/bin/python3 perf/paper-study/mixing_indices.py [STUDY_DIR] [GRANMIX]

STUDY_DIR (default perf/paper-study/study) must hold the full outputs runs/NAME.h5 (they stay
on the machine that ran the study); GRANMIX defaults to build/apps/granmix. Writes
perf/paper-study/mixing/mixing_indices.png and mixing_indices.md."""
import csv
import math
import pathlib
import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from study_outputs import analysed_copy, mean_sem, member_outputs, show_mean_sem  # noqa: E402

study = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "perf/paper-study/study")
granmix = sys.argv[2] if len(sys.argv) > 2 else "build/apps/granmix"
out = pathlib.Path("perf/paper-study/mixing")
out.mkdir(parents=True, exist_ok=True)
SETTINGS = [("mu_0.2", "Hooke, mu = 0.2"), ("mu_0.5", "Hooke, mu = 0.5"), ("mu_0.8", "Hooke, mu = 0.8"),
            ("mu_1.0", "Hooke, mu = 1.0"), ("law_hertz_0.8", "Hertz, mu = 0.8"), ("law_hertz_0.5", "Hertz, mu = 0.5")]
INDICES = [("Lacey", "Lacey M"), ("NNM", "nearest-neighbour index"), ("Doucet_radius", "Doucet (radius)")]
rows = {r["run"]: r for r in csv.DictReader(open(study / "summary.csv"))}


def analysed(path):
    """/analysis of a run's output, from granmix analyze of a copy."""
    with analysed_copy(path, granmix) as f:
        a = f["analysis"]
        return {k: a[k][()] for k in ["t"] + [i for i, _ in INDICES]}


def members(setting):
    return member_outputs(study, setting)


def stopped_members(setting):
    """The outputs of a setting's runs that the guard stopped (up to their last row), when the
    setting has no finished run: drawn to where they stopped, left out of the table."""
    if members(setting):
        return []
    return sorted(study.glob(f".partial/{setting}_m[0-9]/run/{setting}_m[0-9].h5"))


series, stopped = {}, {}
for setting, _ in SETTINGS:
    data = [analysed(p) for p in members(setting)]
    if data:
        series[setting] = data
    cut = [analysed(p) for p in stopped_members(setting)]
    if cut:
        stopped[setting] = cut

lines = ["# Mixing indices of the paper's runs", "",
         "Made by `perf/paper-study/mixing_indices.py` from the runs' snapshots (one a second; "
         "`granmix analyze` with the scene's defaults: the median radius split, Lacey by volume in "
         "cells of 2 largest diameters, at least 5 particles, k = 12 neighbours). Mean over the "
         "members ± the standard error of the mean.", "",
         "| setting | members | P_B [cm/s] | Lacey M, t = 100 s | Lacey M, mean over [0, 100] s "
         "| NNM, t = 100 s | NNM, mean | Doucet (radius), t = 100 s |", "|---|---|---|---|---|---|---|---|"]


def time_mean(t, v, t1=0.0, t2=100.0):
    keep = (t >= t1) & (t <= t2)
    return float(np.trapz(v[keep], t[keep]) / (t[keep][-1] - t[keep][0]))


for setting, label in SETTINGS:
    if setting not in series:
        lines.append(f"| {label} | 0 | | | | | | |")
        continue
    data = series[setting]
    row = rows.get(setting, {})
    p_b = row.get("P_B_cm_s", "")
    sem = row.get("P_B_cm_s_sem", "")
    at_end = {i: mean_sem([d[i][np.argmin(abs(d["t"] - 100.0))] for d in data]) for i, _ in INDICES}
    means = {i: mean_sem([time_mean(d["t"], d[i]) for d in data]) for i, _ in INDICES}
    lines.append(f"| {label} | {len(data)} | {float(p_b):.3g} ± {float(sem):.2g} | " if p_b and sem else
                 f"| {label} | {len(data)} | {p_b} | ")
    lines[-1] += " | ".join(show_mean_sem(*v) for v in (at_end["Lacey"], means["Lacey"], at_end["NNM"], means["NNM"],
                                                         at_end["Doucet_radius"])) + " |"

fig, axes = plt.subplots(1, len(INDICES), figsize=(5 * len(INDICES), 3.8))
for k, (setting, label) in enumerate(SETTINGS):
    if setting not in series:
        continue
    data = series[setting]
    t = data[0]["t"]
    for ax, (index, title) in zip(axes, INDICES):
        v = np.array([np.interp(t, d["t"], d[index]) for d in data])
        mean = v.mean(axis=0)
        line, = ax.plot(t, mean, label=f"{label} ({len(data)})", color=f"C{k}")
        if len(v) > 1:
            sem = v.std(axis=0, ddof=1) / math.sqrt(len(v))
            ax.fill_between(t, mean - sem, mean + sem, color=line.get_color(), alpha=0.25, lw=0)
        ax.set_title(title)
        ax.set_xlabel("t [s]")
        ax.grid(alpha=0.3)
for k, (setting, label) in enumerate(SETTINGS):
    for m, d in enumerate(stopped.get(setting, [])):
        for ax, (index, _) in zip(axes, INDICES):
            ax.plot(d["t"], d[index], color=f"C{k}", lw=0.8, ls="--",
                    label=f"{label}, stopped by the guard ({len(stopped[setting])})" if m == 0 else None)
axes[0].legend(fontsize="small")
fig.tight_layout()
fig.savefig(out / "mixing_indices.png", dpi=120)
plt.close(fig)

# Lacey's dependence on its cell, settled (t = 0) and after 100 s, for the base run's first member.
base = members("mu_0.5")
if base:
    lines += ["", f"Lacey M against the sample cell ({base[0].stem}; by volume, median split):", "",
              "| cell [largest diameters] | t = 0 (settled) | t = 100 s |", "|---|---|---|"]
    for cell in (1, 1.5, 2, 3, 4):
        with analysed_copy(base[0], granmix, "--lacey-cell", str(cell)) as f:
            t, m = f["analysis"]["t"][()], f["analysis"]["Lacey"][()]
        lines.append(f"| {cell} | {m[np.argmin(abs(t))]:.3f} | {m[np.argmin(abs(t - 100))]:.3f} |")

if stopped:
    ends = {name: ", ".join("%.0f" % d["t"][-1] for d in runs) for name, runs in stopped.items()}
    lines += ["", "Drawn dashed, left out of the table: the runs the stability guard stopped before 100 s, up to their "
              "last snapshot: " + ", ".join(f"{name} (ending at {t} s)" for name, t in ends.items()) + "."]
(out / "mixing_indices.md").write_text("\n".join(lines) + "\n")
print("\n".join(lines))
