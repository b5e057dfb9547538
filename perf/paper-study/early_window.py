#!/usr/bin/python3
"""The friction sweep over the window every member survived: the mu = 1.0 members stop when the
stability guard trips (REPORT.md, "mu = 1.0"), so P_B over [0, 100] s does not exist for them;
over [0, T], T the earliest trip, every member of every setting has data. For each setting:
P_B over [0, T] (the paper's equation, the root of the time-mean of Pi^2), <Y> of small and
large at T, Lacey M and the nearest-neighbour index at T where the rows have them; mean over
the members +- the standard error. And, for each stopped run, when and why it stopped.

    /usr/bin/python3 perf/paper-study/early_window.py [STUDY_DIR]

Rows: each finished run's results copy (STUDY_DIR/results/NAME.h5, the /timeseries every
0.05 s); each stopped run's copy in perf/paper-study/stopped-runs/NAME.h5, made here from its
output in STUDY_DIR/.partial/NAME/run/ (which stays on the machine that ran it) the first time,
the same rows every 0.05 s, with the guard's message from its log. Every value from the same
0.05 s rows, P_B by the trapezoid rule on them (beside the run's own P_B over [0, 100] s from
its 0.01 s rows, for the finished runs: the difference the sampling makes). Writes
perf/paper-study/early_window.md."""
import csv
import math
import pathlib
import sys

import h5py
import numpy as np

study = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "perf/paper-study/study")
here = pathlib.Path(__file__).resolve().parent
stopped_dir = here / "stopped-runs"
SETTINGS = [("mu_0.2", 0.2), ("mu_0.35", 0.35), ("mu_0.5", 0.5), ("mu_0.65", 0.65), ("mu_0.8", 0.8), ("mu_1.0", 1.0)]
rows = {r["run"]: r for r in csv.DictReader(open(study / "summary.csv"))}
COLUMNS = ["t", "Pi", "Y_small", "Y_large", "Lacey", "NNM", "bar_force_x", "max_overlap_ratio"]


def stopped_copy(name):
    """The 0.05 s rows of a stopped run, kept in the repository beside its guard message."""
    copy = stopped_dir / f"{name}.h5"
    if not copy.exists():
        output = study / ".partial" / name / "run" / f"{name}.h5"
        if not output.exists():
            return None
        stopped_dir.mkdir(exist_ok=True)
        log = (study / "logs" / f"{name}.log").read_text().strip().splitlines()
        message = next((l for l in reversed(log) if l.startswith("granmix: ")), "")
        with h5py.File(output, "r") as f, h5py.File(copy, "w") as out:
            ts = f["timeseries"]
            t = ts["t"][()]
            keep = np.isclose(np.round(t / 0.05) * 0.05, t, atol=1e-9, rtol=0)
            group = out.create_group("timeseries")
            for k in ts:
                group.create_dataset(k, data=ts[k][()][keep], compression="gzip")
            out.attrs["stopped"] = message
            out.attrs["scene"] = f.attrs["scene"]
    with h5py.File(copy, "r") as f:
        return {k: f["timeseries"][k][()] for k in f["timeseries"] if k in COLUMNS}, str(f.attrs["stopped"])


def finished_rows(name):
    path = study / "results" / f"{name}.h5"
    if not path.exists():
        return None
    with h5py.File(path, "r") as f:
        return {k: f["timeseries"][k][()] for k in f["timeseries"] if k in COLUMNS}


def p_b(t, pi, t2):
    keep = t <= t2 + 1e-9
    return math.sqrt(np.trapz(pi[keep] ** 2, t[keep]) / (t[keep][-1] - t[keep][0]))


def at(t, v, t2):
    return float(v[np.argmin(abs(t - t2))])


def stat(values):
    v = np.array(values, float)
    if len(v) == 0:
        return "–"
    if len(v) == 1:
        return f"{v[0]:.3g} (1)"
    return f"{v.mean():.3g} ± {v.std(ddof=1) / math.sqrt(len(v)):.2g} ({len(v)})"


members, stops = {}, []
for setting, _ in SETTINGS:
    for k in (1, 2, 3):
        name = f"{setting}_m{k}"
        data = finished_rows(name)
        if data is None and rows.get(name, {}).get("state") == "failed":
            got = stopped_copy(name)
            if got:
                data, message = got
                stops.append((name, data["t"][-1], message))
        if data is not None:
            members.setdefault(setting, []).append((name, data))

ends = [d["t"][-1] for ms in members.values() for _, d in ms]
window = math.floor(min(ends) / 0.05) * 0.05
lines = ["# The friction sweep over the window every member survived", "",
         "Made by `perf/paper-study/early_window.py` from the runs' rows every 0.05 s (the results copies of the "
         "finished runs, `stopped-runs/` for the runs the guard stopped). Mean over the members ± the standard error "
         "(the number of members in brackets).", "",
         f"Window: [0, {window:.2f}] s, the earliest end of a member.", "",
         f"| setting | P_B over [0, {window:.2f}] s [cm/s] | <Y> small at {window:.2f} s | <Y> large | Lacey M | NNM |",
         "|---|---|---|---|---|---|"]
for setting, mu in SETTINGS:
    if setting not in members:
        continue
    ms = [d for _, d in members[setting]]
    cells = [stat([100 * p_b(d["t"], d["Pi"], window) for d in ms]),
             stat([at(d["t"], d["Y_small"], window) for d in ms]),
             stat([at(d["t"], d["Y_large"], window) for d in ms])]
    for index in ("Lacey", "NNM"):
        cells.append(stat([at(d["t"], d[index], window) for d in ms if index in d]))
    lines.append(f"| {setting} | " + " | ".join(cells) + " |")

lines += ["", "The sampling's effect on P_B (the finished runs over [0, 100] s: from the 0.05 s rows here against the "
          "run's own P_B from its 0.01 s rows, /summary):", "", "| run | 0.05 s rows | the run's P_B | ratio |",
          "|---|---|---|---|"]
for setting, _ in SETTINGS:
    for name, d in members.get(setting, []):
        own = rows.get(name, {}).get("P_B_cm_s", "")
        if own and d["t"][-1] >= 100 - 1e-9:
            mine = 100 * p_b(d["t"], d["Pi"], 100.0)
            lines.append(f"| {name} | {mine:.4g} | {float(own):.4g} | {mine / float(own):.4f} |")

if stops:
    lines += ["", "The runs the guard stopped:", "", "| run | last row [s] | bar force at the end [N] | "
              "max_overlap_ratio at the last row | the guard's message (up to where it names the files) |",
              "|---|---|---|---|---|"]
    for name, t_end, message in stops:
        d = dict(members_named for ms in members.values() for members_named in ms)[name]
        lines.append(f"| {name} | {t_end:.2f} | {d['bar_force_x'][-1]:.0f} | {d['max_overlap_ratio'][-1]:.3f} | "
                     f"{message.split('; the output')[0].replace('|', '/')} |")
(here / "early_window.md").write_text("\n".join(lines) + "\n")
print("\n".join(lines))
