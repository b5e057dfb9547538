#!/usr/bin/python3
"""The numbers of REPORT.md from a paper study folder (granmix study apps/studies/paper.toml -o DIR).

    /usr/bin/python3 perf/paper-study/earlier-10s/compare.py perf/paper-study/run [--figure OUT.png]

A run that failed part way (the engine's stability guard) leaves its rows in
DIR/.partial/NAME/NAME.h5; it has no /summary. So that every run is compared over the same
time, P_B is recomputed here from each file's /timeseries over the common window [0, T], T =
the shortest run's last row, with the trapezoid rule on Pi_x^2, Pi_y^2, Pi_z^2 as
granmix::analysis::time_averaged does (checked against /summary P_B for the finished runs over
their own window). <Y> likewise: at t = 0, at T, and its time mean over [0, T].
"""
import argparse
import csv
import pathlib

import h5py
import numpy as np


def p_b(t, ts, t2):
    keep = t <= t2 + 1e-12
    tt = t[keep]
    total = 0.0
    for axis in ("Pi_x", "Pi_y", "Pi_z"):
        total += np.trapz(ts[axis][keep] ** 2, tt) / (tt[-1] - tt[0])
    return 100 * np.sqrt(total)  # cm/s


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dir")
    ap.add_argument("--figure", help="P_B against mu over the common window, with the least-squares line")
    args = ap.parse_args()
    d = pathlib.Path(args.dir)
    if (d / "summary.csv").exists():
        rows = list(csv.DictReader(open(d / "summary.csv")))
    else:  # the study is still going: the runs with output so far, no aliases
        names = sorted({p.stem for p in (d / "runs").glob("*.h5")} | {p.name for p in (d / ".partial").iterdir()})
        rows = [dict(run=n, aliases="", state="?", t2="nan", P_B_cm_s="nan") for n in names]
    runs = {}
    for r in rows:
        name = r["run"]
        f = d / "runs" / f"{name}.h5"
        partial = not f.exists()
        if partial:
            f = d / ".partial" / name / f"{name}.h5"
        if not f.exists():
            print(f"{name}: no output ({r['state']})")
            continue
        with h5py.File(f, "r") as h:
            ts = {k: h["timeseries"][k][()] for k in ("t", "Pi_x", "Pi_y", "Pi_z", "Y_small", "Y_large", "Y_all", "max_overlap_ratio")}
        runs[name] = dict(row=r, ts=ts, partial=partial, t_end=float(ts["t"][-1]))
        for a in filter(None, r["aliases"].split(";")):
            runs[a] = runs[name]
    distinct = {id(v): v for v in runs.values()}.values()
    print(f"runs: {len(distinct)} with output; ends: " + ", ".join(
        f"{v['row']['run']} {v['t_end']:.2f} s{' (failed)' if v['partial'] else ''}" for v in distinct))
    print("check, finished runs: P_B recomputed over their own window vs /summary (cm/s):")
    for v in distinct:
        if not v["partial"] and v["row"]["t2"] != "nan":  # a running study has no t2 yet
            print(f"  {v['row']['run']}: {p_b(v['ts']['t'], v['ts'], float(v['row']['t2'])):.6f} vs {float(v['row']['P_B_cm_s']):.6f}")

    def p_b_over(name, t2):
        v = runs.get(name)
        return p_b(v["ts"]["t"], v["ts"], t2) if v else float("nan")

    def y_over(name, col, t2):
        """<Y> at t = 0, at t2, and its time mean over [0, t2]."""
        v = runs.get(name)
        if not v:
            return (float("nan"),) * 3
        t, y = v["ts"]["t"], v["ts"][col]
        keep = t <= t2 + 1e-12
        return y[0], y[keep][-1], np.trapz(y[keep], t[keep]) / (t[keep][-1] - t[0])

    def window(names):
        """The group's common window: up to the shortest of its runs."""
        return min(runs[n]["t_end"] for n in names if n in runs)

    print("\nevery distinct run over its own length [0, t_end]: P_B [cm/s]; <Y> small, large: t=0 -> t_end (mean); max overlap ratio")
    for v in distinct:
        n = v["row"]["run"]
        te = v["t_end"]
        s, l = y_over(n, "Y_small", te), y_over(n, "Y_large", te)
        print(f"  {n:15s} t_end {te:5.2f}  P_B {p_b_over(n, te):7.4f}  small {s[0]:.4f} -> {s[1]:.4f} ({s[2]:.4f})"
              f"  large {l[0]:.4f} -> {l[1]:.4f} ({l[2]:.4f})  overlap max {v['ts']['max_overlap_ratio'].max():.3f}"
              f"  {'stopped by the guard' if v['partial'] else 'finished'}")

    def compare(title, names, fit_x=None, figure=None):
        present = [n for n in names if n in runs]
        if len(present) < 2:
            print(f"\n{title}: fewer than two runs with output")
            return
        T = window(present)
        print(f"\n{title}, common window [0, {T:.2f}] s")
        vals = []
        for n in present:
            s, l = y_over(n, "Y_small", T), y_over(n, "Y_large", T)
            vals.append(p_b_over(n, T))
            print(f"  {n:15s} P_B {vals[-1]:.4f} cm/s  <Y> small {s[0]:.4f} -> {s[1]:.4f}, large {l[0]:.4f} -> {l[1]:.4f}")
        print(f"  last / first - 1 = {100 * (vals[-1] / vals[0] - 1):+.2f} %;  (max - min) / mean = "
              f"{100 * (max(vals) - min(vals)) / np.mean(vals):.2f} %")
        if fit_x is not None:
            x = np.array([fit_x[names.index(n)] for n in present])
            y = np.array(vals)
            slope, icpt = np.polyfit(x, y, 1)
            res = y - (slope * x + icpt)
            r2 = 1 - res @ res / ((y - y.mean()) @ (y - y.mean()))
            print(f"  least squares: P_B = {slope:.4f} x + {icpt:.4f} cm/s, R^2 = {r2:.4f}")
            if figure:
                import matplotlib
                matplotlib.use("Agg")
                import matplotlib.pyplot as plt
                fig, ax = plt.subplots(figsize=(6, 4))
                ax.plot(x, y, "o", label="runs")
                xs = np.linspace(x.min(), x.max(), 50)
                ax.plot(xs, slope * xs + icpt, "-", label=f"least squares: {slope:.3g} mu + {icpt:.3g}, $R^2$ = {r2:.3f}")
                ax.set_xlabel("friction mu")
                ax.set_ylabel(r"$P_B$ [cm/s]")
                ax.set_title(f"P_B against mu over the common window [0, {T:.2f}] s")
                ax.grid(alpha=0.3)
                ax.legend(fontsize="small")
                fig.tight_layout()
                fig.savefig(figure, dpi=120)
                print(f"  figure: {figure}")

    mus = [0.2, 0.35, 0.5, 0.65, 0.8, 1.0]
    mu_names = [f"mu_{m}" for m in mus]
    compare("P_B against mu, all six", mu_names, mus, args.figure)
    longer = [n for n in mu_names if n in runs and runs[n]["t_end"] > 5]
    compare("P_B against mu, the runs longer than 5 s", longer, [mus[mu_names.index(n)] for n in longer],
            args.figure.replace(".png", "_longer.png") if args.figure else None)
    compare("density 500, 700, 900", ["rho_500.0", "rho_700.0", "rho_900.0"])
    compare("Young's modulus 0.6e7, 1.0e7, 1.4e7", ["E_6e06", "E_1e07", "E_1.4e07"])
    compare("Hooke versus Hertz, mu = 0.5", ["law_hooke_0.5", "law_hertz_0.5"])
    compare("Hooke versus Hertz, mu = 0.8", ["law_hooke_0.8", "law_hertz_0.8"])


if __name__ == "__main__":
    main()
