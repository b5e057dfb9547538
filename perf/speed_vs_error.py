#!/usr/bin/python3
"""Speed against error, for each time scheme (gear6, verlet) and dt = t_c / k:
  impacts  a binary collision of two of the paper's smallest spheres (granmix_impact_error),
           head-on and oblique (tangential speed 0.3 of the approach speed), Hooke and Hertz:
           the largest relative error over 8 onset phases of the normal restitution e, the
           contact duration t_c, the largest overlap h_max and (oblique) the tangential
           restitution e_t, and the rebound spin's error, each against the same scheme at t_c/4000;
  cost     the wall time per simulated second of the stirred paper bed at each setting: 1 s of
           stirring from the settled bed's checkpoint, one thread, the settings interleaved,
           ROUNDS rounds, the median (run it on a quiet machine);
  table    the table a user reads: per setting the impact errors, the bed's dt-induced bias with
           its ensemble error (perf/ensemble_bias.py's ensemble.csv), the cost, and the cheapest
           setting that meets (a) 1 % impact error and (b) a bed bias below the ensemble error;
           and the plot of error against cost.

t_c is the engine's shortest contact time, the one `time.dt = "auto"` uses (Hooke: 2.947e-4 s
for two r = 5 mm spheres of the paper's material), so k means the same in every part.

    perf/speed_vs_error.py impacts --build build --out perf/results/speed_vs_error
    perf/speed_vs_error.py cost --build build --out perf/results/speed_vs_error --bed BED.checkpoint.h5 [--rounds 3]
    perf/speed_vs_error.py table --out perf/results/speed_vs_error --ensemble perf/results/ensemble

Needs h5py, numpy, matplotlib (Debian: /usr/bin/python3).
"""
import argparse
import csv
import io
import math
import os
import pathlib
import statistics
import subprocess
import sys
import time

import h5py
import matplotlib

from ensemble_bias import bed_run_command, remove_outputs  # perf/, beside this script

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SCHEMES = ("gear6", "verlet")
STARTS = ("step", "touch")  # contact.tangential_start
VARIANTS = [(s, t) for s in SCHEMES for t in STARTS]
LAWS = ("hooke", "hertz")
GEOMETRIES = {"headon": 0.0, "oblique": 0.3}
KS = (10, 15, 20, 30, 50, 100, 200)
COST_KS = (10, 15, 20, 30, 50)
T_C_HOOKE = 2.947e-4  # the engine's t_c of the paper's smallest pair (granmix_impact_error prints it)



def run(cmd, **kw):
    print("$ " + " ".join(str(c) for c in cmd), file=sys.stderr, flush=True)
    return subprocess.run([str(c) for c in cmd], check=True, **kw)


def impact_csv(out_dir, variant, law, geometry):
    return out_dir / f"impact_{variant[0]}_{variant[1]}_{law}_{geometry}.csv"


def impacts(a, out_dir):
    exe = pathlib.Path(a.build) / "perf" / "granmix_impact_error"
    for variant in VARIANTS:
        for law in LAWS:
            for geometry, ratio in GEOMETRIES.items():
                text = run([exe, "--law", law, "--scheme", variant[0], "--tangential-start", variant[1],
                            "--tangential-ratio", ratio, "--k", ",".join(map(str, KS))], capture_output=True, text=True).stdout
                impact_csv(out_dir, variant, law, geometry).write_text(text)
                print(text)


def read_impact(out_dir, variant, law, geometry):
    path = impact_csv(out_dir, variant, law, geometry)
    lines = [line for line in path.read_text().splitlines() if not line.startswith("#")]
    return {int(r["k"]): {k: float(v) for k, v in r.items()} for r in csv.DictReader(io.StringIO("\n".join(lines)))}


def cost(a, out_dir):
    path = out_dir / "cost.csv"
    fields = ["round", "scheme", "tangential_start", "k", "dt", "duration", "wall_s", "wall_per_sim_s"]
    print(f"date: {time.strftime('%Y-%m-%d %H:%M:%S', time.gmtime())} UTC; load: {os.getloadavg()}", flush=True)
    granmix = a.granmix or str(pathlib.Path(a.build) / "apps" / "granmix")
    rows = []
    for rnd in range(1, a.rounds + 1):
        # Every k with the default start, and the "touch" start beside it at k = 30 (its cost).
        for k, start in [(k, "step") for k in COST_KS] + [(30, "touch")]:
            for scheme in SCHEMES:
                out = pathlib.Path(a.scratch) / f"cost_{scheme}_{start}_{k}.h5"
                cmd = bed_run_command(granmix, a.bed, out, scheme, k, a.cost_duration, [f"contact.tangential_start={start}"])
                t0 = time.monotonic()
                run(cmd, capture_output=True)
                wall = time.monotonic() - t0
                with h5py.File(out, "r") as f:
                    dt = float(f.attrs["dt"])
                remove_outputs(out)
                rows.append({"round": rnd, "scheme": scheme, "tangential_start": start, "k": k, "dt": dt, "duration": a.cost_duration,
                             "wall_s": f"{wall:.3f}", "wall_per_sim_s": f"{wall / a.cost_duration:.3f}"})
                print(rows[-1], flush=True)
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        w.writerows(rows)
    print(f"load at the end: {os.getloadavg()}; wrote {path}")


def read_cost(out_dir):
    path = out_dir / "cost.csv"
    if not path.exists():
        return {}
    by = {}
    with open(path) as f:
        for r in csv.DictReader(f):
            by.setdefault((r["scheme"], r["tangential_start"], int(r["k"])), []).append(float(r["wall_per_sim_s"]))
    return {key: statistics.median(v) for key, v in by.items()}


def read_ensemble(path):
    if path is None or not (path / "ensemble.csv").exists():
        return {}
    with open(path / "ensemble.csv") as f:
        rows = list(csv.DictReader(f))
    return {(r["scheme"], int(r["k"])): r for r in rows if int(r["members"]) > 1}


def impact_error(out_dir, variant, k):
    """Largest error over laws and geometries of e, t_c, h_max, e_t and the rebound spin; that of
    the normal quantities alone (e, t_c, h_max); and the spin's alone."""
    normal, tangential, spin = 0.0, 0.0, 0.0
    for law in LAWS:
        for geometry in GEOMETRIES:
            r = read_impact(out_dir, variant, law, geometry)[k]
            for q in ("restitution_rel_error", "duration_rel_error", "max_overlap_rel_error"):
                normal = max(normal, r[q])
            if geometry == "oblique":
                tangential = max(tangential, r["tangential_restitution_error"])
                spin = max(spin, r["spin_rel_error"])
    return max(normal, tangential, spin), normal, spin


def table(a, out_dir):
    cost_of = read_cost(out_dir)
    # Settings without a measured cost (k outside COST_KS) get the scheme's median measured wall
    # time per step times k / t_c steps per simulated second (marked "~" in the table).
    per_step = {}
    for s in SCHEMES:
        x = [c * T_C_HOOKE / k for (sc, st, k), c in cost_of.items() if sc == s and st == "step"]
        if x:
            per_step[s] = statistics.median(x)
    # Or from a measured wall time per particle-step (--cost-per-particle-step gear6=US,verlet=US,
    # microseconds on the 1.6k bed, e.g. granmix_bench_scene's, interleaved): the same "~" marking.
    if a.cost_per_particle_step:
        for item in a.cost_per_particle_step.split(","):
            s, us = item.split("=")
            per_step.setdefault(s, float(us) * 1e-6 * 1600)
    ens = read_ensemble(pathlib.Path(a.ensemble) if a.ensemble else None)
    for law in LAWS:
        for geometry in GEOMETRIES:
            print(f"\n{law}, {geometry} (largest error over 8 onset phases against t_c/4000 of the same variant; "
                  "relative, e_t absolute)")
            cols = ["e", "t_c", "h_max"] + (["e_t", "spin"] if geometry == "oblique" else [])
            head = "| k |" + "".join(f" {v[0]}/{v[1]}: {cols[0]} |" + "".join(f" {c} |" for c in cols[1:]) for v in VARIANTS)
            print(head)
            print("|---" * (head.count("|") - 1) + "|")
            rows = {v: read_impact(out_dir, v, law, geometry) for v in VARIANTS}
            for k in KS:
                cells = []
                for v in VARIANTS:
                    r = rows[v][k]
                    cells += [f"{r['restitution_rel_error']:.2e}", f"{r['duration_rel_error']:.2e}",
                              f"{r['max_overlap_rel_error']:.2e}"]
                    if geometry == "oblique":
                        cells += [f"{r['tangential_restitution_error']:.2e}", f"{r['spin_rel_error']:.2e}"]
                print(f"| {k} | " + " | ".join(cells) + " |")

    # The table a user reads. The bed's statistics are those of the free members (ensemble_bias.py
    # counts a member whose bar jammed apart; files written before it did have only all-member ones).
    def free_stat(e, q):
        key = q + "_free_mean" if q + "_free_mean" in e else q + "_mean"
        return float(e[key]), float(e[key.replace("_mean", "_se")])

    ref = None
    if ens:
        # The finest Gear-6 setting with a full ensemble (as many members as the largest one).
        full = max(int(e["members"]) for e in ens.values())
        ref_key = max((key for key in ens if key[0] == "gear6" and int(ens[key]["members"]) >= full),
                      key=lambda key: key[1], default=None)
        ref = ens.get(ref_key) if ref_key else None
    print("\nPer setting: the worst impact error (relative, over Hooke/Hertz, head-on/oblique, e, t_c, h_max, e_t, "
          "rebound spin), that of the normal quantities (e, t_c, h_max), the spin's alone, the bed's difference from the "
          "reference with its combined standard error, the cost")
    print("| scheme | tangential_start | k | dt [s] | impact error | normal impact error | spin error | bed P_B diff. [mm/s] | "
          "bed <Y>_small diff. (of H_PB) | bed <Y>_large diff. (of H_PB) | wall s per simulated s (1 thread) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    plot = {v: [] for v in VARIANTS}
    for v in VARIANTS:
        s = v[0]
        for k in KS:
            worst, normal, spin = impact_error(out_dir, v, k)
            bed_cells, bed_ok = [], None
            e = ens.get((s, k)) if v[1] == "step" else None  # the ensembles ran the default start
            if e and ref:
                bed_ok = True
                for q, scale in (("P_B", 1e3), ("Y_small", 1.0), ("Y_large", 1.0)):
                    m, se = (x * scale for x in free_stat(e, q))
                    if e is ref:
                        bed_cells.append("reference")
                        continue
                    rm, rse = (x * scale for x in free_stat(ref, q))
                    d = m - rm
                    c = math.hypot(se, rse)
                    bed_ok = bed_ok and abs(d) <= 2 * c
                    bed_cells.append(f"{d:+.4f} ± {c:.4f}{' *' if abs(d) > 2 * c else ''}")
            else:
                bed_cells = ["–"] * 3
            cps = cost_of.get((s, v[1], k))
            cost_cell = f"{cps:.1f}" if cps else "–"
            if not cps and s in per_step:
                cps = per_step[s] * k / T_C_HOOKE
                cost_cell = f"~{cps:.1f}"
            print(f"| {s} | {v[1]} | {k} | {T_C_HOOKE / k:.3e} | {worst:.2e} | {normal:.2e} | {spin:.2e} | "
                  + " | ".join(bed_cells) + f" | {cost_cell} |")
            plot[v].append((k, worst, cps if cps else math.nan, bed_ok, normal))
    def cheapest(ok):
        return f"t_c/{min(ok)[1]} ({min(ok)[0]:.1f} s per simulated s)" if ok else "none measured"
    for v in VARIANTS:
        ok_a = [(cps, k) for k, worst, cps, _, _ in plot[v] if cps == cps and worst <= 0.01]
        ok_n = [(cps, k) for k, _, cps, _, normal in plot[v] if cps == cps and normal <= 0.01]
        ok_b = [(cps, k) for k, _, cps, bed_ok, _ in plot[v] if cps == cps and bed_ok]
        print(f"{v[0]}/{v[1]}: cheapest with impact error <= 1 %: {cheapest(ok_a)}; with the normal impact error <= 1 %: "
              f"{cheapest(ok_n)}; with bed bias within 2 standard errors: {cheapest(ok_b)}")

    for s in SCHEMES:
        if (s, "touch", 30) in cost_of and (s, "step", 30) in cost_of:
            print(f"{s}: cost of tangential_start touch / step at t_c/30: "
                  f"{cost_of[(s, 'touch', 30)] / cost_of[(s, 'step', 30)]:.3f} (medians of interleaved rounds)")

    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for v, mark in zip(VARIANTS, ("o-", "o:", "s-", "s:")):
        pts = [(cps, worst) for k, worst, cps, _, _ in plot[v]]
        ax.loglog([p[0] for p in pts], [p[1] for p in pts], mark, label=f"{v[0]}, tangential_start {v[1]}")
        for (k, _, _, _, _), p in zip(plot[v], pts):
            ax.annotate(f"t_c/{k}", p, fontsize=6)
    ax.axhline(0.01, color="grey", lw=0.8, ls=":")
    ax.set_xlabel("wall s per simulated s, paper bed, 1 thread (measured, or µs per step x k / t_c)")
    ax.set_ylabel("worst binary-impact relative error")
    ax.set_title("Speed against error")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out_dir / "speed_vs_error_schemes.png", dpi=110)
    print(f"\nwrote {out_dir / 'speed_vs_error_schemes.png'}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("part", choices=["impacts", "cost", "table"])
    ap.add_argument("--build", default="build")
    ap.add_argument("--granmix", default=None, help="granmix binary (default BUILD/apps/granmix)")
    ap.add_argument("--out", default="perf/results/speed_vs_error")
    ap.add_argument("--bed", default=None, help="settled bed's checkpoint (cost)")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--cost-duration", type=float, default=1.0)
    ap.add_argument("--scratch", default="/tmp")
    ap.add_argument("--ensemble", default=None, help="perf/ensemble_bias.py's OUT folder (table)")
    ap.add_argument("--cost-per-particle-step", default=None,
                    help="gear6=US,verlet=US: measured µs per particle-step (1.6k bed, 1 thread) for settings without cost.csv rows")
    a = ap.parse_args()
    out_dir = pathlib.Path(a.out)
    out_dir.mkdir(parents=True, exist_ok=True)
    {"impacts": impacts, "cost": cost, "table": table}[a.part](a, out_dir)


if __name__ == "__main__":
    main()
