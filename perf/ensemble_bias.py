#!/usr/bin/python3
"""The stirred paper bed's dt-induced bias against its ensemble error, per time scheme.

For each setting (scheme, k), with dt = t_c / k (`time.dt = "auto"`, `time.dt_safety = 1/k`:
t_c the engine's shortest contact time, so k means what it means in granmix_impact_error),
MEMBERS runs start from one settled bed's checkpoint (`--initial-checkpoint`, with its contact
history), each with its velocities perturbed by up to AMPLITUDE m/s per component
(`ensemble.member` = 1..MEMBERS): the bed is chaotic, so the members are independent samples of
the run at that dt. Each run stirs for DURATION s (the bar turns at period / 2 = 10 s, so 12 s
contain a stroke end); P_B over [0, DURATION] and the final <Y> of small and large particles are
read from its output.

    perf/ensemble_bias.py --granmix build/apps/granmix --out perf/results/ensemble \\
        --runs /work/ensemble [--settings gear6:30,verlet:30,gear6:10,verlet:10] [--members 8]
        [--duration 12] [--jobs 2] [--bed BED.checkpoint.h5] [--stop-at HH:MM]

Resumable: every finished run is one row of OUT/runs.csv (its wall time, rc and observables),
and a later invocation (on this machine or another, with the same bed) runs only the settings'
members that have no row yet, in the order given; --stop-at starts no run after that UTC time.
Runs go JOBS at a time, one thread each (their wall times are costs only on a quiet machine;
perf/RESULTS.md measures the cost per step separately, interleaved). Writes OUT/runs.csv and
OUT/ensemble.csv (per setting: members, jammed members, the median P_B, mean and standard error
of each observable over all members and over the free ones) and prints a Markdown table in which
each setting's difference from the reference setting (--reference, default the finest k of the
first scheme) is given over the free members, with its combined standard error.
Needs h5py and numpy (Debian: /usr/bin/python3).
"""
import argparse
import csv
import datetime
import math
import os
import pathlib
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

import h5py
import numpy as np

OBSERVABLES = ("P_B", "Y_small", "Y_large")
RUN_FIELDS = ["scheme", "k", "member", "rc", "dt", "steps", "wall_s", "P_B", "Y_small", "Y_large", "max_overlap", "error"]


def read_output(path):
    with h5py.File(path, "r") as f:
        ts = f["timeseries"]
        return {"dt": float(f.attrs["dt"]), "P_B": float(f["summary"].attrs["P_B"]),
                "Y_small": float(ts["Y_small"][-1]), "Y_large": float(ts["Y_large"][-1]),
                "max_overlap": float(np.max(ts["max_overlap_ratio"][:]))}


def remove_outputs(out):
    """A run's output file and the checkpoint and XDMF files beside it."""
    for p in (out, out.with_suffix(".checkpoint.h5"), out.with_suffix(".xdmf")):
        p.unlink(missing_ok=True)


def bed_run_command(granmix, bed, out, scheme, k, duration, more=()):
    """`granmix run` of the stirred bed from the settled checkpoint `bed`: one thread, dt = t_c / k,
    DURATION s with P_B over all of it, a snapshot and a checkpoint only at the end; `more` adds
    "table.key=value" overrides."""
    d = duration
    cmd = [granmix, "run", "--initial-checkpoint", str(bed), "-o", str(out), "-q", "--threads", "1",
           "--set", f"integrator.scheme={scheme}", "--set", 'time.dt="auto"', "--set", f"time.dt_safety={1.0 / k!r}",
           "--set", f"time.duration={d!r}", "--set", f"analysis.window=[0.0, {d!r}]",
           "--set", f"output.snapshot_interval={d!r}", "--set", f"output.checkpoint_interval={d!r}"]
    for override in more:
        cmd += ["--set", override]
    return cmd


def one_run(a, scheme, k, member, runs_dir):
    out = runs_dir / f"{scheme}_k{k}_m{member}.h5"
    remove_outputs(out)
    d = a.duration
    cmd = bed_run_command(a.granmix, a.bed, out, scheme, k, d,
                          [f"ensemble.velocity_perturbation={a.amplitude!r}", f"ensemble.member={member}"])
    t0 = time.monotonic()
    proc = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.monotonic() - t0
    print("$ " + " ".join(cmd) + f"   # rc {proc.returncode}, {wall:.1f} s", file=sys.stderr, flush=True)
    row = {"scheme": scheme, "k": k, "member": member, "rc": proc.returncode, "wall_s": f"{wall:.2f}"}
    if proc.returncode != 0:
        row["error"] = proc.stderr.strip().splitlines()[-1] if proc.stderr.strip() else "?"
        return row
    row.update(read_output(out))
    row["steps"] = round(d / row["dt"])
    if not a.keep:
        remove_outputs(out)
    return row


def load_runs(path):
    if not path.exists():
        return []
    with open(path) as f:
        return list(csv.DictReader(f))


# A member whose P_B is below this fraction of the median P_B of all runs is counted as jammed:
# its bar stood against the force-limited drive for most of the window (one such run, held at
# the 400 N limit from t = 1.2 s, had 4.9 mm/s against 16-21 for every other run). A jam is
# another state of the bed, not a dt bias, so the differences between settings are taken over
# the free members; the jammed ones are counted beside them.
JAM_FRACTION = 0.5


def mean_se(x):
    x = np.asarray(x, dtype=float)
    return (float(x.mean()) if len(x) else math.nan,
            float(x.std(ddof=1) / math.sqrt(len(x))) if len(x) > 1 else math.nan)


def summarize(runs, settings):
    ok = [r for r in runs if str(r["rc"]) == "0"]
    jam_line = JAM_FRACTION * float(np.median([float(r["P_B"]) for r in ok])) if ok else 0.0
    table = []
    for scheme, k in settings:
        rows = [r for r in ok if r["scheme"] == scheme and int(r["k"]) == k]
        failed = [r for r in runs if r["scheme"] == scheme and int(r["k"]) == k and str(r["rc"]) != "0"]
        free = [r for r in rows if float(r["P_B"]) >= jam_line]
        s = {"scheme": scheme, "k": k, "members": len(rows), "failed": len(failed), "jammed": len(rows) - len(free),
             "jam_below_P_B": jam_line}
        if rows:
            s["dt"] = float(rows[0]["dt"])
            s["wall_s_median"] = float(np.median([float(r["wall_s"]) for r in rows]))
            s["max_overlap"] = max(float(r["max_overlap"]) for r in rows)
            s["P_B_median"] = float(np.median([float(r["P_B"]) for r in rows]))
        for q in OBSERVABLES:
            s[q + "_mean"], s[q + "_se"] = mean_se([float(r[q]) for r in rows])
            s[q + "_free_mean"], s[q + "_free_se"] = mean_se([float(r[q]) for r in free])
        table.append(s)
    return table

def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--granmix", default="build/apps/granmix")
    ap.add_argument("--out", default="perf/results/ensemble")
    ap.add_argument("--runs", default="/tmp/granmix_ensemble", help="folder for the runs' output files")
    ap.add_argument("--settings", default="gear6:30,verlet:30,gear6:10,verlet:10,gear6:20,verlet:20,gear6:50,verlet:50")
    ap.add_argument("--reference", default=None, help="scheme:k of the reference (default: the finest k of the first scheme)")
    ap.add_argument("--members", type=int, default=8)
    ap.add_argument("--amplitude", type=float, default=1e-9)
    ap.add_argument("--duration", type=float, default=12.0)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--bed", default=None, help="settled bed's checkpoint (default: settle one into RUNS/bed.h5)")
    ap.add_argument("--stop-at", default=None, help="UTC HH:MM after which no run is started")
    ap.add_argument("--keep", action="store_true", help="keep the runs' output files")
    ap.add_argument("--table-only", action="store_true", help="run nothing: summarize OUT/runs.csv")
    a = ap.parse_args()
    settings = [(s.split(":")[0], int(s.split(":")[1])) for s in a.settings.split(",")]
    out_dir, runs_dir = pathlib.Path(a.out), pathlib.Path(a.runs)
    out_dir.mkdir(parents=True, exist_ok=True)
    runs_dir.mkdir(parents=True, exist_ok=True)
    runs_csv = out_dir / "runs.csv"
    runs = load_runs(runs_csv)
    print(f"date: {time.strftime('%Y-%m-%d %H:%M:%S', time.gmtime())} UTC; load: {os.getloadavg()}", flush=True)

    if not a.table_only:
        if a.bed is None:
            a.bed = str(runs_dir / "bed.checkpoint.h5")
            if not pathlib.Path(a.bed).exists():
                subprocess.run([a.granmix, "run", "--set", "time.duration=0", "-o", str(runs_dir / "bed.h5"), "-q",
                                "--threads", str(a.jobs)], check=True)
        done = {(r["scheme"], int(r["k"]), int(r["member"])) for r in runs}
        todo = [(s, k, m) for s, k in settings for m in range(1, a.members + 1) if (s, k, m) not in done]
        stop = None
        if a.stop_at:
            hh, mm = map(int, a.stop_at.split(":"))
            now = datetime.datetime.now(datetime.timezone.utc)
            stop = now.replace(hour=hh, minute=mm, second=0, microsecond=0)
            if stop < now:
                stop += datetime.timedelta(days=1)
        new_file = not runs_csv.exists()
        with open(runs_csv, "a", newline="") as f, ThreadPoolExecutor(max_workers=a.jobs) as pool:
            w = csv.DictWriter(f, fieldnames=RUN_FIELDS, extrasaction="ignore")
            if new_file:
                w.writeheader()

            def task(item):
                if stop and datetime.datetime.now(datetime.timezone.utc) >= stop:
                    return None
                return one_run(a, *item, runs_dir)

            for row in pool.map(task, todo):
                if row is None:
                    continue
                w.writerow(row)
                f.flush()
                runs.append({k: str(v) for k, v in row.items()})

    table = summarize(runs, settings)
    with open(out_dir / "ensemble.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(table[0].keys()))
        w.writeheader()
        w.writerows(table)
    complete = [s for s in table if s["members"] > 1]
    if not complete:
        print("no setting has two members yet")
        return
    if a.reference:
        rs, rk = a.reference.split(":")
        ref = next(s for s in complete if s["scheme"] == rs and s["k"] == int(rk))
    else:
        ref = max((s for s in complete if s["scheme"] == settings[0][0]), key=lambda s: s["k"])
    print(f"\nStirred paper bed (Hooke, 1600 particles), {a.duration} s from one settled bed, members perturbed by "
          f"{a.amplitude} m/s; mean ± standard error of the mean over the free members (a member with P_B below "
          f"{JAM_FRACTION} x the median of all runs, {ref['jam_below_P_B'] * 1e3:.1f} mm/s, is counted as jammed and "
          f"left out); difference from {ref['scheme']} t_c/{ref['k']} ± the combined standard error (* where it "
          f"exceeds 2 of them)")
    print("| scheme | k | dt [s] | members | jammed | P_B median [mm/s] | P_B [mm/s] | diff. | <Y>_small (of H_PB) | diff. "
          "| <Y>_large (of H_PB) | diff. | max overlap / r_eff | median wall s |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for s in complete:
        cells = []
        for q, scale in (("P_B", 1e3), ("Y_small", 1.0), ("Y_large", 1.0)):
            m, e = s[q + "_free_mean"] * scale, s[q + "_free_se"] * scale
            cells.append(f"{m:.4f} ± {e:.4f}")
            if s is ref:
                cells.append("–")
            else:
                d = m - ref[q + "_free_mean"] * scale
                c = math.hypot(e, ref[q + "_free_se"] * scale)
                cells.append(f"{d:+.4f} ± {c:.4f}{' *' if abs(d) > 2 * c else ''}")
        print(f"| {s['scheme']} | {s['k']} | {s['dt']:.3e} | {s['members']}{' (' + str(s['failed']) + ' failed)' if s['failed'] else ''} | "
              f"{s['jammed']} | {s['P_B_median'] * 1e3:.2f} | " + " | ".join(cells) + f" | {s['max_overlap']:.3f} | {s['wall_s_median']:.0f} |")
    print(f"\nwrote {runs_csv} and {out_dir / 'ensemble.csv'}")


if __name__ == "__main__":
    main()
