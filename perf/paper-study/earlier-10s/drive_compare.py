#!/usr/bin/python3
"""The main job with the rigid drive and with the force-limited one, side by side, from the
output files alone (REPORT.md, "The force-limited drive"):

  /usr/bin/python3 perf/paper-study/earlier-10s/drive_compare.py FIGURE.png LABEL=FILE.h5 [LABEL=FILE.h5 ...]

Each file is a `granmix run` output with the bar columns (bar_x, bar_position, bar_force_x,
bar_stalled_steps) and, for the P_B without the stroke ends, `granmix analyze FILE
--exclude-stroke-ends H` run on it beforehand (its /summary attributes). Prints, per run: the
largest overlap around each stroke end (the quarter period before and after it), the bar's
force (median over each stroke's middle half, and its largest push), the time the drive stood
still and how far the bar travelled in each stroke, P_B with and without the stroke ends, and
<Y> of the small and large particles at the end and averaged over the run. Writes a figure of
the bar's force and of the largest overlap over time for every run."""
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def load(path):
    with h5py.File(path, "r") as f:
        ts = {k: f["timeseries"][k][()] for k in f["timeseries"]}
        summary = dict(f["summary"].attrs) if "summary" in f else {}
        scene = f.attrs["scene"]
    scene = scene.decode() if isinstance(scene, bytes) else scene
    period = stroke = None
    for line in scene.splitlines():
        if line.startswith("period = "):
            period = float(line.split("=")[1])
        if line.startswith("stroke = "):
            stroke = float(line.split("=")[1])
    return ts, summary, period, stroke


def report(label, path):
    ts, summary, period, stroke = load(path)
    t, dt_row = ts["t"], ts["t"][1] - ts["t"][0]
    steps_per_row = None
    with h5py.File(path, "r") as f:
        dt = float(f.attrs["dt"])
    steps_per_row = round(dt_row / dt)
    half = 0.5 * period
    ends = np.arange(half, t[-1] + 1e-9, half)
    print(f"## {label}: {path}, t = 0 .. {t[-1]:.2f} s")
    print("| stroke end t_k [s] | largest overlap in [t_k - T/4, t_k + T/4] | at t [s] |")
    print("|---|---|---|")
    for tk in ends:
        m = (t >= tk - 0.5 * half) & (t <= tk + 0.5 * half)
        k = np.argmax(np.where(m, ts["max_overlap_ratio"], -1))
        print(f"| {tk:g} | {ts['max_overlap_ratio'][k]:.3f} | {t[k]:.2f} |")
    print()
    print("| stroke [s] | median bar force, middle half [N] | largest push [N] | stood still [s] | travel / stroke |")
    print("|---|---|---|---|---|")
    for s0 in np.arange(0, t[-1] - 1e-9, half):
        s1 = s0 + half
        m = (t > s0) & (t <= s1 + 1e-9)
        mid = (t >= s0 + 0.25 * half) & (t <= s0 + 0.75 * half)
        forward = int(round(s0 / half)) % 2 == 0
        push = -ts["bar_force_x"][m] if forward else ts["bar_force_x"][m]
        stood = ts["bar_stalled_steps"][m].sum() * dt
        pos = ts["bar_position"][(t >= s0 - 1e-9) & (t <= s1 + 1e-9)]
        travel = (pos.max() - pos.min()) / stroke
        print(f"| {s0:g}-{s1:g} ({'out' if forward else 'back'}) | {np.median(ts['bar_force_x'][mid]):.0f} | "
              f"{push.max():.0f} | {stood:.2f} | {travel:.3f} |")
    print()
    pb = summary.get("P_B")
    pb_wo = summary.get("P_B_without_stroke_ends")
    h = summary.get("exclude_stroke_ends")
    print(f"P_B over {summary.get('window')}: {100 * pb:.3f} cm/s" if pb is not None else "P_B: not in /summary")
    if pb_wo is not None:
        print(f"P_B without [t_k - {h:g}, t_k + {h:g}] s: {100 * pb_wo:.3f} cm/s "
              f"(kept {summary.get('kept_time_without_stroke_ends'):.2f} s of the window)")
    for c in ("Y_small", "Y_large", "Y_all"):
        print(f"<{c}>: t = 0 {ts[c][0]:.4f}, end {ts[c][-1]:.4f}, mean over the run {np.mean(ts[c]):.4f}")
    print(f"largest overlap over the run: {ts['max_overlap_ratio'].max():.3f}; "
          f"stood still {ts['bar_stalled_steps'].sum() * dt:.2f} s of {t[-1]:.2f} s")
    print()
    return t, ts


def main():
    figure, runs = sys.argv[1], sys.argv[2:]
    fig, (ax_f, ax_o) = plt.subplots(2, 1, figsize=(9, 6.5), sharex=True)
    for arg in runs:
        label, path = arg.split("=", 1)
        t, ts = report(label, path)
        ax_f.plot(t, ts["bar_force_x"], lw=0.7, label=label)
        ax_o.plot(t, ts["max_overlap_ratio"], lw=0.7, label=label)
    ax_f.set_ylabel("x-force of the particles on the bar [N]")
    ax_f.axhline(0, color="k", lw=0.4)
    ax_f.legend()
    ax_o.set_ylabel("largest overlap / reduced radius")
    ax_o.set_xlabel("t [s]")
    ax_o.axhline(0.5, color="k", lw=0.4, ls=":")
    fig.tight_layout()
    fig.savefig(figure, dpi=110)
    print(f"wrote {figure}")


if __name__ == "__main__":
    main()
