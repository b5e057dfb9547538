#!/usr/bin/python3
"""Speed against error: the time step dt = t_c / k against
  (a) a binary collision (granmix_impact_error: restitution and contact duration of two of the
      smallest spheres, Hooke and Hertz, against dt = t_c / 4000), and
  (b) the stirred paper bed (granmix run from one settled bed: P_B over [0, T] and the final
      <Y> of small and large particles, against the finest k of the list), with the wall time
      per simulated second of each run.

t_c is the engine's shortest contact time, the one `time.dt = "auto"` uses: each bed run is
`--set time.dt="auto" --set time.dt_safety=1/k`, so k means the same in both parts.

    perf/speed_vs_error.py --build build-perf --out perf/results/speed_vs_error [--duration 0.5]
        [--k 10,15,20,30,50,100,200] [--threads 2] [--bed BED.h5]

Writes OUT/impact_<law>.csv, OUT/bed.csv, OUT/speed_vs_error.png and prints Markdown tables.
Needs h5py, numpy, matplotlib (Debian: /usr/bin/python3).
"""
import argparse
import csv
import io
import os
import pathlib
import subprocess
import sys
import time

import h5py
import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def run(cmd, **kw):
    print("$ " + " ".join(str(c) for c in cmd), file=sys.stderr, flush=True)
    return subprocess.run([str(c) for c in cmd], check=True, **kw)


def impact_table(build, law, ks):
    exe = pathlib.Path(build) / "perf" / "granmix_impact_error"
    out = run([exe, "--law", law, "--k", ",".join(map(str, ks))], capture_output=True, text=True).stdout
    header = [line for line in out.splitlines() if line.startswith("#")]
    rows = list(csv.DictReader(io.StringIO("\n".join(line for line in out.splitlines() if not line.startswith("#")))))
    return header, rows


def read_bed_output(out, row):
    with h5py.File(out, "r") as f:
        row["dt"] = float(f.attrs["dt"])
        row["P_B"] = float(f["summary"].attrs["P_B"])
        ts = f["timeseries"]
        row["Y_small"] = float(ts["Y_small"][-1])
        row["Y_large"] = float(ts["Y_large"][-1])
        row["max_overlap"] = float(np.max(ts["max_overlap_ratio"][:]))
    return row


def bed_run(granmix, bed, k, duration, threads, out_dir, previous):
    out = pathlib.Path(out_dir) / f"bed_k{k}.h5"
    if k in previous and previous[k].get("rc") == "0" and out.exists():
        old = previous[k]
        print(f"reusing {out} (wall {old['wall_s']} s from the run that wrote it)", file=sys.stderr)
        row = {"k": k, "rc": 0, "wall_s": float(old["wall_s"]), "wall_per_sim_s": float(old["wall_per_sim_s"])}
        return read_bed_output(out, row)
    cmd = [granmix, "run", "--initial", bed, "-o", out, "-q", "--threads", threads,
           "--set", 'time.dt="auto"', "--set", f"time.dt_safety={1.0 / k!r}",
           "--set", f"time.duration={duration!r}", "--set", f"analysis.window=[0.0, {duration!r}]",
           "--set", f"output.snapshot_interval={duration!r}", "--set", f"output.checkpoint_interval={duration!r}"]
    t0 = time.monotonic()
    proc = subprocess.run([str(c) for c in cmd], capture_output=True, text=True)
    wall = time.monotonic() - t0
    print("$ " + " ".join(str(c) for c in cmd) + f"   # rc {proc.returncode}, {wall:.1f} s", file=sys.stderr, flush=True)
    row = {"k": k, "rc": proc.returncode, "wall_s": wall, "wall_per_sim_s": wall / duration}
    if proc.returncode != 0:
        row["error"] = proc.stderr.strip().splitlines()[-1] if proc.stderr.strip() else "?"
        return row
    return read_bed_output(out, row)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default="build-perf")
    ap.add_argument("--granmix", default=None, help="granmix binary (default BUILD/apps/granmix)")
    ap.add_argument("--out", default="perf/results/speed_vs_error")
    ap.add_argument("--k", default="10,15,20,30,50,100,200")
    ap.add_argument("--duration", type=float, default=0.5)
    ap.add_argument("--threads", default="2")
    ap.add_argument("--bed", default=None, help="settled bed (default: settle one into OUT/bed.h5)")
    ap.add_argument("--reuse", action="store_true", help="reuse the bed runs of OUT/bed.csv whose outputs exist")
    a = ap.parse_args()
    ks = [int(k) for k in a.k.split(",")]
    out_dir = pathlib.Path(a.out)
    out_dir.mkdir(parents=True, exist_ok=True)
    granmix = a.granmix or str(pathlib.Path(a.build) / "apps" / "granmix")
    print(f"date: {time.strftime('%Y-%m-%d %H:%M:%S', time.gmtime())} UTC; load: {os.getloadavg()}", flush=True)

    impacts = {}
    for law in ("hooke", "hertz"):
        header, rows = impact_table(a.build, law, ks)
        impacts[law] = rows
        with open(out_dir / f"impact_{law}.csv", "w") as f:
            f.write("\n".join(header) + "\n")
            w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
            w.writeheader()
            w.writerows(rows)
        print("\n" + "\n".join(header))
        print("| k | dt [s] | e | rel. error of e | t_c rel. error | max overlap / r_eff |")
        print("|---|---|---|---|---|---|")
        for r in rows:
            print(f"| {r['k']} | {float(r['dt']):.3e} | {float(r['restitution']):.6f} | "
                  f"{float(r['restitution_rel_error']):.2e} | {float(r['duration_rel_error']):.2e} | "
                  f"{float(r['max_overlap_over_r_eff']):.4f} |")

    bed = a.bed
    if bed is None:
        bed = str(out_dir / "bed.h5")
        if not pathlib.Path(bed).exists():
            run([granmix, "run", "--set", "time.duration=0", "-o", bed, "-q", "--threads", a.threads])
    previous = {}
    if a.reuse and (out_dir / "bed.csv").exists():
        with open(out_dir / "bed.csv") as f:
            previous = {int(r["k"]): r for r in csv.DictReader(f)}
    beds = [bed_run(granmix, bed, k, a.duration, a.threads, out_dir, previous) for k in ks]
    ref = max((r for r in beds if r["rc"] == 0), key=lambda r: r["k"])
    for r in beds:
        if r["rc"] == 0:
            for q in ("P_B", "Y_small", "Y_large"):
                r[q + "_rel_error"] = abs(r[q] / ref[q] - 1)
    fields = ["k", "rc", "dt", "wall_s", "wall_per_sim_s", "P_B", "P_B_rel_error", "Y_small", "Y_small_rel_error",
              "Y_large", "Y_large_rel_error", "max_overlap", "error"]
    with open(out_dir / "bed.csv", "w") as f:
        w = csv.DictWriter(f, fieldnames=fields, extrasaction="ignore")
        w.writeheader()
        w.writerows(beds)
    print(f"\nStirred paper bed (Hooke), T = {a.duration} s from one settled bed, {a.threads} threads; "
          f"reference k = {ref['k']}")
    print("| k | dt [s] | wall s per simulated s | P_B [cm/s] | P_B rel. diff. | <Y>_small | rel. diff. | <Y>_large | rel. diff. | max overlap / r_eff |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for r in beds:
        if r["rc"] != 0:
            print(f"| {r['k']} | – | – | exit {r['rc']}: {r.get('error', '')} | | | | | | |")
            continue
        print(f"| {r['k']} | {r['dt']:.3e} | {r['wall_per_sim_s']:.1f} | {100 * r['P_B']:.4f} | {r['P_B_rel_error']:.2e} | "
              f"{r['Y_small']:.5f} | {r['Y_small_rel_error']:.2e} | {r['Y_large']:.5f} | {r['Y_large_rel_error']:.2e} | "
              f"{r['max_overlap']:.3f} |")

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for law, rows in impacts.items():
        k = np.array([float(r["k"]) for r in rows])
        axes[0].loglog(k, [float(r["restitution_rel_error"]) for r in rows], "o-", label=f"{law}: restitution")
        axes[0].loglog(k, [float(r["duration_rel_error"]) for r in rows], "s--", label=f"{law}: contact duration")
    axes[0].set_xlabel("k = t_c / dt")
    axes[0].set_ylabel("relative error vs dt = t_c/4000")
    axes[0].set_title("Binary collision (Gear-6)")
    axes[0].grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=8)
    ok = [r for r in beds if r["rc"] == 0 and r["k"] != ref["k"]]
    cost = [1.0 / r["dt"] for r in ok]  # steps per simulated second: the exact cost; wall times are in the table
    for q, mark in (("P_B", "o-"), ("Y_small", "s--"), ("Y_large", "^:")):
        axes[1].loglog(cost, [max(r[q + "_rel_error"], 1e-12) for r in ok], mark, label=q)
    for r in ok:
        axes[1].annotate(f"t_c/{r['k']}", (1.0 / r["dt"], max(r["P_B_rel_error"], 1e-12)), fontsize=7)
    axes[1].set_xlabel("steps per simulated second (1/dt)")
    axes[1].set_ylabel(f"relative difference vs t_c/{ref['k']}")
    axes[1].set_title(f"Stirred paper bed, T = {a.duration} s")
    axes[1].grid(True, which="both", alpha=0.3)
    axes[1].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out_dir / "speed_vs_error.png", dpi=110)
    print(f"\nwrote {out_dir}/impact_hooke.csv, impact_hertz.csv, bed.csv, speed_vs_error.png")


if __name__ == "__main__":
    main()
