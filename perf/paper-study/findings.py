#!/usr/bin/python3
"""The numbers of REPORT.md, from what the study wrote: summary.csv (the setting rows: the
members' mean and standard error), strokes.csv and the results copies results/NAME.h5.

    /usr/bin/python3 perf/paper-study/findings.py [STUDY_DIR] > perf/paper-study/findings.md

STUDY_DIR defaults to perf/paper-study/study (what `granmix study apps/studies/paper.toml -o
perf/paper-study/study` wrote, and the repository keeps of it). Every comparison says whether
the difference exceeds two combined standard errors, sqrt(se_a^2 + se_b^2): the report's rule
for a finding. A setting whose members have not all finished is marked (n of 3)."""
import csv
import math
import pathlib
import sys

import h5py
import numpy as np

from study_outputs import relative_change

study = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "perf/paper-study/study")
rows = {r["run"]: r for r in csv.DictReader(open(study / "summary.csv"))}
strokes = list(csv.DictReader(open(study / "strokes.csv"))) if (study / "strokes.csv").exists() else []


def setting(name):
    """The setting row (mean over its members) of name or of the setting it is an alias of."""
    if name in rows and rows[name].get("member") == "all":
        return rows[name]
    for r in rows.values():
        if r.get("member") == "all" and name in r["aliases"].split(";"):
            return r
    return None


def value(name, column):
    """(mean, standard error, members) of a column of a setting; None when it has no value."""
    r = setting(name)
    if r is None or r.get(column, "") == "":
        return None
    sem = r.get(column + "_sem", "")
    return float(r[column]), (float(sem) if sem != "" else float("nan")), int(r["members"])


def show(v, digits=3):
    if v is None:
        return "–"
    mean, sem, n = v
    text = f"{mean:.{digits}g} ± {sem:.2g}" if math.isfinite(sem) else f"{mean:.{digits}g}"
    return text + ("" if n == 3 else f" ({n} of 3)")


def compare(a, b, what="difference"):
    """b - a with its combined error and the verdict."""
    if a is None or b is None:
        return "not yet run"
    d = b[0] - a[0]
    e = math.hypot(a[1], b[1])
    if not math.isfinite(e):
        return f"{what} {d:+.3g} (a setting of one member: no error bar, no verdict)"
    ratio = abs(d) / e if e > 0 else float("inf")
    verdict = "**beyond 2 SE**" if ratio > 2 else "within 2 SE"
    return f"{what} {d:+.3g} ± {e:.2g} ({ratio:.1f} SE: {verdict})"


def relative(a, b):
    """(b - a) / a in % with its first-order error."""
    if a is None or b is None:
        return "–"
    return relative_change(a, b, " (one member: no error bar)")


def start_of(name, column):
    """The t = 0 value of a /timeseries column in the setting's first member's results copy."""
    r = setting(name)
    if r is None:
        return None
    members = [k for k, v in rows.items() if v.get("setting") == r["setting"] and v.get("member") != "all"]
    for m in members:
        f = study / "results" / f"{m}.h5"
        if f.exists():
            with h5py.File(f, "r") as h:
                return float(h["timeseries"][column][0])
    return None


def members_of(name):
    """The member runs of name's setting (their results copies are results/RUN.h5)."""
    r = setting(name)
    if r is None:
        return []
    return [k for k, v in rows.items() if v.get("setting") == r["setting"] and v.get("member") != "all"]


def late_mean(name, column, t1, t2):
    """(mean, standard error, members) over the setting's members of each member's time mean of
    a /timeseries column over [t1, t2] s (the rows every 0.05 s, trapezoids); None when no
    member has the window."""
    means = []
    for m in members_of(name):
        f = study / "results" / f"{m}.h5"
        if not f.exists():
            continue
        with h5py.File(f, "r") as h:
            t = np.asarray(h["timeseries"]["t"])
            y = np.asarray(h["timeseries"][column])
        keep = (t >= t1 - 1e-9) & (t <= t2 + 1e-9)
        if keep.sum() < 2 or t[keep][-1] < t2 - 1e-6:
            continue
        tk, yk = t[keep], y[keep]
        means.append(float(np.sum(0.5 * (yk[1:] + yk[:-1]) * np.diff(tk)) / (tk[-1] - tk[0])))
    if not means:
        return None
    v = np.array(means)
    sem = v.std(ddof=1) / math.sqrt(len(v)) if len(v) > 1 else float("nan")
    return float(v.mean()), float(sem), len(v)


def highest_finished_mu():
    """The highest friction of the sweep whose setting has finished members: 1.0 when it ran."""
    for mu in ("1.0", "0.8", "0.65", "0.5"):
        if value(f"mu_{mu}", "P_B_cm_s") is not None:
            return mu
    return "1.0"


print("# The paper's study: the numbers\n")
print(f"Made by `perf/paper-study/findings.py {study}` from summary.csv, strokes.csv and results/.")
print("Each value is the mean over a setting's members ± the standard error of that mean.\n")

print("## Every setting\n")
print("| setting | P_B [cm/s] | mean Pi over [1, 100] s [cm/s] | P_B's error from the strokes of one run [cm/s] "
      "| <Y> small, final | <Y> large, final | wall time per run [min] |")
print("|---|---|---|---|---|---|---|")
for r in rows.values():
    if r.get("member") != "all":
        continue
    n = int(r["members"])
    wall = float(r["wall_seconds"]) / 60 / n if n and r["wall_seconds"] else float("nan")
    print(f"| {r['run']} | {show(value(r['run'], 'P_B_cm_s'))} | {show(value(r['run'], 'Pi_mean_cm_s'))} | "
          f"{show(value(r['run'], 'P_B_stroke_sem_cm_s'), 2)} | {show(value(r['run'], 'Y_small_final'))} | "
          f"{show(value(r['run'], 'Y_large_final'))} | {wall:.1f} |")

print("\n## The time step: dt = \"auto\" (t_c/15) against the paper's 1e-5 s\n")
for paper, auto in (("mu_0.5", "dt_auto_hooke_0.5"), ("law_hertz_0.8", "dt_auto_hertz_0.8")):
    for column in ("P_B_cm_s", "Y_small_final", "Y_large_final", "Y_small_mean", "Y_large_mean"):
        print(f"- {auto} against {paper}, {column}: auto {show(value(auto, column))}, paper's dt "
              f"{show(value(paper, column))}; {compare(value(paper, column), value(auto, column), 'auto - paper')}")

print("\n## Small particles sink, large ones rise\n")
for name in ("mu_0.2", "mu_0.5", "mu_1.0", "rho_500.0", "rho_900.0", "law_hertz_0.5"):
    y0s, y0l = start_of(name, "Y_small"), start_of(name, "Y_large")
    if y0s is None:
        continue
    print(f"- {name}: small {y0s:.3f} -> {show(value(name, 'Y_small_final'))}, large {y0l:.3f} -> "
          f"{show(value(name, 'Y_large_final'))} (t = 0 -> 100 s)")

print("\n## P_B against friction\n")
mus = [0.2, 0.35, 0.5, 0.65, 0.8, 1.0]
points = [(mu, value(f"mu_{mu}", "P_B_cm_s")) for mu in mus]
for mu, v in points:
    print(f"- mu = {mu}: P_B = {show(v)} cm/s, mean Pi = {show(value(f'mu_{mu}', 'Pi_mean_cm_s'))} cm/s")
fit = study / "figures" / "fig6_PB_mu_fit.csv"
if fit.exists():
    f = next(csv.DictReader(open(fit)))
    print(f"- straight line ({'weighted by 1/SE^2' if f['weighted'] == '1' else 'unweighted'}, {f['runs']} "
          f"settings): slope {float(f['slope_cm_s_per_unit']):.3g} ± {float(f['slope_se']):.2g} cm/s per unit of mu, "
          f"intercept {float(f['intercept_cm_s']):.3g} ± {float(f['intercept_se']):.2g} cm/s, R² = {float(f['r2']):.3f}")
done = [(mu, v) for mu, v in points if v is not None]
if len(done) >= 3:
    x = np.array([mu for mu, _ in done])
    y = np.array([v[0] for _, v in done])
    e = np.array([v[1] for _, v in done])
    w = 1 / e**2
    design = np.column_stack([x, np.ones(len(x))])
    coef = np.linalg.solve(design.T @ (design * w[:, None]), design.T @ (w * y))
    chi2 = float(np.sum(w * (y - design @ coef) ** 2))
    print(f"- linear? chi² of the weighted line = {chi2:.1f} for {len(x) - 2} degrees of freedom "
          f"(a straight line within the error bars gives about {len(x) - 2})")
top = highest_finished_mu()  # mu = 1.0 when its members finished, else the highest that did
print(f"- mu = 0.2 against {top}: {compare(value('mu_0.2', 'P_B_cm_s'), value(f'mu_{top}', 'P_B_cm_s'))} cm/s")

print("\n## More mixing, faster segregation\n")
for column in ("Y_small_final", "Y_large_final", "Y_small_mean", "Lacey_final", "NNM_final"):
    print(f"- {column}: mu = 0.2 {show(value('mu_0.2', column))}, mu = {top} {show(value(f'mu_{top}', column))}; "
          f"{compare(value('mu_0.2', column), value(f'mu_{top}', column), f'{top} - 0.2')}")

print("\n## Density\n")
for column in ("P_B_cm_s", "Pi_mean_cm_s", "Y_small_final", "Y_large_final", "Y_all_final", "Y_small_mean",
               "Y_large_mean", "Lacey_final", "NNM_final"):
    print(f"- {column}: 500 {show(value('rho_500.0', column))}, 700 {show(value('mu_0.5', column))}, "
          f"900 {show(value('rho_900.0', column))}; "
          f"{compare(value('rho_900.0', column), value('rho_500.0', column), '500 - 900')}")
# The paper's late stage: where the large (and small) particles sit over the last 20 s, each
# member's time mean of <Y> (less noisy than the one sample at 100 s), and the bed's height
# H_PB [m] (the paper: "looser packing of the particles in the top layers").
for column in ("Y_large", "Y_small", "H_PB"):
    late = {rho: late_mean(name, column, 80.0, 100.0) for rho, name in (("500", "rho_500.0"), ("700", "mu_0.5"),
                                                                         ("900", "rho_900.0"))}
    print(f"- {column} over [80, 100] s: 500 {show(late['500'])}, 700 {show(late['700'])}, 900 {show(late['900'])}; "
          f"{compare(late['900'], late['500'], '500 - 900')}")

print("\n## Young's modulus\n")
# The paper: P_B and its x, y, z parts "decrease slightly as the values of E increase", within 2 %.
for column in ("P_B_cm_s", "P_B_x_cm_s", "P_B_y_cm_s", "P_B_z_cm_s", "Pi_mean_cm_s", "Y_small_final",
               "Y_large_final"):
    lo, mid, hi = value("E_6e06", column), value("E_1e07", column), value("E_1.4e07", column)
    print(f"- {column}: 0.6e7 {show(lo)}, 1e7 {show(mid)}, 1.4e7 {show(hi)}; 0.6e7 -> 1.4e7 {relative(lo, hi)}; "
          f"{compare(lo, hi, '1.4e7 - 0.6e7')}")

print("\n## Hooke against Hertz\n")
for mu in ("0.5", "0.8"):
    a, b = value(f"law_hooke_{mu}", "P_B_cm_s"), value(f"law_hertz_{mu}", "P_B_cm_s")
    print(f"- mu = {mu}: Hooke {show(a)}, Hertz {show(b)} cm/s; Hertz against Hooke {relative(a, b)}; {compare(a, b)}")
for law in ("hooke", "hertz"):
    print(f"- {law}: P_B from mu = 0.5 to 0.8 {relative(value(f'law_{law}_0.5', 'P_B_cm_s'), value(f'law_{law}_0.8', 'P_B_cm_s'))}")

print("\n## P_B stroke by stroke\n")
by = {}
for s in strokes:
    by.setdefault(s["setting"], {}).setdefault(int(s["stroke"]), []).append(float(s["P_B_cm_s"]))
per_member = {}
for s in strokes:
    per_member.setdefault(s["setting"], {}).setdefault(s["member"], {})[int(s["stroke"])] = float(s["P_B_cm_s"])
for name in ("mu_0.2", "mu_0.35", "mu_0.5", "mu_0.65", "mu_0.8", "mu_1.0", "law_hertz_0.8", "mu_0.5_400s"):
    if name not in by:
        continue
    cells = []
    for k in sorted(by[name]):
        v = np.array(by[name][k])
        sem = v.std(ddof=1) / math.sqrt(len(v)) if len(v) > 1 else float("nan")
        cells.append(f"{v.mean():.2f}" + (f"±{sem:.2f}" if math.isfinite(sem) else ""))
    print(f"- {name} (cm/s, strokes 0, 1, ...): " + ", ".join(cells))
    # How much it falls: the last two strokes' mean over the first two's, per member.
    ratios = [np.mean([m[8], m[9]]) / np.mean([m[0], m[1]]) for m in per_member[name].values() if all(k in m for k in (0, 1, 8, 9))]
    if ratios:
        v = np.array(ratios)
        sem = v.std(ddof=1) / math.sqrt(len(v)) if len(v) > 1 else float("nan")
        print(f"  strokes 8-9 over strokes 0-1: {v.mean():.3f}" + (f" ± {sem:.3f}" if math.isfinite(sem) else "") +
              f" ({len(v)} of 3)")

print("\n## P_B by the paper's equation and the plain time mean of Pi(t) over [1, 100] s\n")
print("| setting | P_B (root of the time-mean of Pi², [0, 100] s) | mean of Pi(t) over [1, 100] s | ratio |")
print("|---|---|---|---|")
for r in rows.values():
    if r.get("member") != "all" or r["run"].startswith("mu_0.5_400s"):
        continue
    a, b = value(r["run"], "P_B_cm_s"), value(r["run"], "Pi_mean_cm_s")
    print(f"| {r['run']} | {show(a)} | {show(b)} | {b[0] / a[0]:.3f} |" if a and b else f"| {r['run']} | – | – | – |")

print("\n## The drive: the rigid bar against the 400 N force-limited drive\n")
for mu in ("0.2", "0.5", "1.0"):
    rigid, limited = f"mu_{mu}", f"drive400_{mu}"
    print(f"- mu = {mu}: P_B rigid {show(value(rigid, 'P_B_cm_s'))}, 400 N {show(value(limited, 'P_B_cm_s'))} cm/s; "
          f"the 400 N bar stood still {show(value(limited, 'bar_stalled_fraction'))} of its steps, its shortest "
          f"stroke {show(value(limited, 'bar_travel_min'))} m")
    if limited in by:
        stall = {}
        for s in strokes:
            if s["setting"] == limited:
                stall.setdefault(int(s["stroke"]), []).append((float(s["bar_stalled"]), float(s["bar_travel_m"])))
        travel = [1000 * b for v in stall.values() for _, b in v]
        print(f"  - travel per stroke over all its members' strokes: {min(travel):.0f}-{max(travel):.0f} mm; "
              f"<Y> small at the end, rigid {show(value(rigid, 'Y_small_final'))}, 400 N "
              f"{show(value(limited, 'Y_small_final'))}")
        print("  - per stroke (mean over members: stood still, travel in mm): " + ", ".join(
            f"{100 * np.mean([a for a, _ in v]):.0f} % / {1000 * np.mean([b for _, b in v]):.0f}" for _, v in sorted(stall.items())))

print("\n## The error of one run's P_B: from its strokes against the ensemble's spread\n")
print("| setting | SE from the strokes of one run (mean over members) | SD of the members' P_B (the spread of one run) |")
print("|---|---|---|")
for r in rows.values():
    if r.get("member") != "all" or r.get("P_B_cm_s_sem", "") == "":
        continue
    n = int(r["members"])
    print(f"| {r['run']} | {float(r['P_B_stroke_sem_cm_s']):.3f} | {float(r['P_B_cm_s_sem']) * math.sqrt(n):.3f} |")
