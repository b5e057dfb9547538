#!/usr/bin/python3
"""Figures of granmix runs, after the paper's:

  pi.png                Pi(t) in cm/s (Fig. 4), one line per file, P_B in the legend
  Y.png                 <Y>(t) of small (solid), large (dashed) and all (dotted) particles
                        (Figs. 5, 7, 8)
  mixing.png            the mixing indices of the field beside the paper's, one panel each
                        (MIXING_INDICES: Lacey, NNM, Doucet_radius, Doucet_position), one line
                        per file
  particles_<stem>.png  x-y projection of the particles at chosen times, drawn to scale and
                        coloured by radius, with the bar and H_PB (Fig. 2)

    plot.py RUN.h5 [RUN.h5 ...] -o DIR [--times 0 10 400]
    plot.py --manifest DIR/figures.toml -o DIR/figures     (what `granmix study` calls)

A manifest (written by `granmix study`: src/study/figure_manifest.hpp) maps names (runs,
members, settings, aliases) to the results files of their finished members ([runs], paths
relative to the manifest), names its summary.csv and which of its rows is each setting's
([settings]), and lists the figures ([[figure]]: name, kind, runs, and per kind: Y columns;
fit x; particles times; table row_key, column_key). A name with several members (an ensemble)
is drawn as the members' mean with a band of one standard error of the mean (pi, Y), and its
P_B is the setting row's mean with its standard error from summary.csv (fit, table). Kinds:
  pi         Pi(t) of the runs                                   -> NAME.png
  Y          <Y>(t) of the runs, the chosen columns              -> NAME.png
  lacey      Lacey's mixing index M(t) of the runs               -> NAME.png
  series     any /timeseries column of the runs against t (column) -> NAME.png
  fit        P_B against a scene key with its straight line      -> NAME.png, NAME_fit.csv
             (least squares weighted by 1/SE^2 when every point has an error bar: slope and
             intercept with their standard errors, R^2)
  particles  particle views of one run (the first member) at the given times -> NAME.png
  table      P_B [cm/s], rows and columns by two scene keys      -> NAME.csv, NAME.md
             (mean +- standard error with ensembles)

Every measure is read by its column name from the file: from /timeseries when the run
recorded it there (finer), else from /analysis (written by granmix's analysis::write_analysis);
which columns there are is the file's (granmix's analysis::state_measures()). Several files share the line
plots; their legend names the scene parameters that differ between them (the file name when
none do). Needs h5py, numpy and matplotlib (Debian: /usr/bin/python3).
"""
import argparse
import csv
import pathlib
import sys
import tomllib

import h5py
import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import EllipseCollection  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402

# The mixing indices' columns (0 segregated, 1 random for Lacey and NNM; 0 mixed for Doucet's),
# one panel each in mixing.png, with their axis labels.
MIXING_INDICES = {
    "Lacey": "Lacey $M$",
    "NNM": "nearest-neighbour index",
    "Doucet_radius": r"Doucet $\lambda$ (radius)",
    "Doucet_position": r"Doucet $\lambda$ (t = 0 position)",
}


def column_names(f):
    """The measures a file holds: its /timeseries and /analysis columns, t aside."""
    names = []
    for group in ("timeseries", "analysis"):
        g = f.get(group)
        if g is None:
            continue
        for name, item in g.items():
            if name != "t" and name not in names and isinstance(item, h5py.Dataset) and item.ndim == 1:
                names.append(name)
    return names


class Run:
    """What the figures need from one file."""

    def __init__(self, path):
        self.path = pathlib.Path(path)
        with h5py.File(self.path, "r") as f:
            self.scene = tomllib.loads(f.attrs["scene"])
            self.series = {name: self._column(f, name) for name in column_names(f)}
            summary = f.get("summary")
            self.p_b = float(summary.attrs["P_B"]) if summary is not None and "P_B" in summary.attrs else None
            self.snapshots = sorted((float(g.attrs["t"]), name) for name, g in f.get("snapshots", {}).items())
            ts = f.get("timeseries")
            # Where the bar stood (bar_position; older files have only the schedule, bar_x).
            column = next((c for c in ("bar_position", "bar_x") if ts is not None and c in ts), None)
            self.bar_x = (ts["t"][()], ts[column][()]) if column else None

    @staticmethod
    def _column(f, name):
        """(t, values) of a measure, or None: /timeseries if it holds finite values, else /analysis."""
        for group in ("timeseries", "analysis"):
            g = f.get(group)
            if g is not None and name in g and "t" in g:
                t, v = g["t"][()], g[name][()]
                if len(t) != len(v):
                    print(f"plot.py: /{group}/{name} and /{group}/t differ in length, ignored", file=sys.stderr)
                    continue
                keep = np.isfinite(v)  # rows written before the column was added read NaN
                if keep.sum() >= 1:
                    return t[keep], v[keep]
        return None

    def snapshot(self, t):
        """The snapshot nearest to time t: (time, x, r)."""
        time, name = min(self.snapshots, key=lambda s: abs(s[0] - t))
        with h5py.File(self.path, "r") as f:
            g = f["snapshots"][name]
            return time, g["x"][()], g["r"][()]


class Group:
    """A name of the manifest: its finished members (one for a run) and its summary.csv row."""

    def __init__(self, name, members, row=None):
        self.name = name
        self.members = members
        self.row = row or {}
        self.scene = members[0].scene
        self.path = members[0].path

    def p_b(self):
        """P_B [cm/s] and its standard error (None: no error bar) from the summary row, else
        the members' own."""
        value = self.row.get("P_B_cm_s", "")
        if value != "":
            sem = self.row.get("P_B_cm_s_sem", "")
            return float(value), (float(sem) if sem != "" else None)
        values = [100 * m.p_b for m in self.members if m.p_b is not None]
        if not values:
            return None, None
        sem = float(np.std(values, ddof=1) / np.sqrt(len(values))) if len(values) > 1 else None
        return float(np.mean(values)), sem

    def series(self, name):
        """(t, mean, standard error or None) of a measure over the members that have it."""
        got = [m.series[name] for m in self.members if m.series.get(name) is not None]
        if not got:
            return None
        t = got[0][0]
        values = np.array([v if len(v) == len(t) and np.array_equal(tt, t) else np.interp(t, tt, v) for tt, v in got])
        if len(values) == 1:
            return t, values[0], None
        return t, values.mean(axis=0), values.std(axis=0, ddof=1) / np.sqrt(len(values))


def flatten(table, prefix=""):
    out = {}
    for key, value in table.items():
        if isinstance(value, dict):
            out.update(flatten(value, prefix + key + "."))
        else:
            out[prefix + key] = value
    return out


def labels(runs):
    """Legend names: the scene keys whose values differ between the files (output.* aside)."""
    if len(runs) == 1:
        return [runs[0].path.stem]
    flat = [flatten(r.scene) for r in runs]
    keys = sorted(set().union(*flat))
    ignored = ("output.", "ensemble.member")  # where a run wrote, and which member it is
    differ = [k for k in keys if not k.startswith(ignored) and len({repr(f.get(k)) for f in flat}) > 1]
    # Only the keys every file has, where there are such: a key that only newer runs write (a
    # newer analysis option) says nothing of how the runs differ in what they simulate.
    differ = [k for k in differ if all(k in f for f in flat)] or differ
    if not differ:
        return [r.path.stem for r in runs]

    def short(key):
        return key.split(".")[-1]

    def label(f):
        # wall_material.* follows material.* unless set: the same "friction = 0.2" once only
        parts = []
        for k in differ:
            part = f"{short(k)} = {f.get(k)}"
            if part not in parts:
                parts.append(part)
        return ", ".join(parts[:3])

    return [label(f) for f in flat]


def as_group(run):
    return run if isinstance(run, Group) else Group(run.path.stem, [run])


def draw_series(ax, group, name, scale=1.0, style="-", colour=None, label=None):
    """One measure of a group: the members' mean, with a band of one standard error."""
    s = group.series(name)
    if s is None:
        return False
    t, mean, sem = s
    line, = ax.plot(t, scale * mean, style, color=colour, label=label)
    if sem is not None:
        ax.fill_between(t, scale * (mean - sem), scale * (mean + sem), color=line.get_color(), alpha=0.25, lw=0)
    return True


def members_note(group):
    return f", {len(group.members)} members" if len(group.members) > 1 else ""


def plot_pi(runs, names, out, title="Mixing parameter"):
    fig, ax = plt.subplots(figsize=(7, 4))
    for run, name in zip(runs, names):
        group = as_group(run)
        p_b, sem = group.p_b()
        label = name
        if p_b is not None:
            label += f" (P_B = {p_b:.3g}" + (f" ± {sem:.2g}" if sem is not None else "") + f" cm/s{members_note(group)})"
        if not draw_series(ax, group, "Pi", 100, label=label):
            print(f"plot.py: {group.path}: no Pi in /timeseries or /analysis (run the analysis first)", file=sys.stderr)
    ax.set_xlabel("t [s]")
    ax.set_ylabel(r"$\Pi$ [cm/s]")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def plot_y(runs, names, out, columns=("small", "large", "all"), title="Normalised mean height by particle size"):
    fig, ax = plt.subplots(figsize=(8.5, 4))
    styles = {"Y_small": ("-", "small"), "Y_large": ("--", "large"), "Y_all": (":", "all")}
    styles = {k: v for k, v in styles.items() if v[1] in columns}
    for k, (run, name) in enumerate(zip(runs, names)):
        group = as_group(run)
        colour = f"C{k}"
        for column, (style, _) in styles.items():
            draw_series(ax, group, column, 1.0, style, colour)
        ax.plot([], [], "-", color=colour, label=name + members_note(group))  # one legend entry per run
    for style, what in styles.values():
        ax.plot([], [], style, color="0.4", label=what)
    ax.set_xlabel("t [s]")
    ax.set_ylabel(r"$\langle Y \rangle = \langle y \rangle / H_{PB}$")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), fontsize="small")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def plot_column(runs, names, column, out, ylabel=None, title=None):
    """One /timeseries (or /analysis) column of each run against t, the members' mean with a
    band of one standard error."""
    fig, ax = plt.subplots(figsize=(7, 4))
    for run, name in zip(runs, names):
        group = as_group(run)
        if not draw_series(ax, group, column, label=name + members_note(group)):
            print(f"plot.py: {group.path}: no {column} in /timeseries or /analysis", file=sys.stderr)
    ax.set_xlabel("t [s]")
    ax.set_ylabel(ylabel or column)
    ax.set_title(title or column)
    ax.grid(alpha=0.3)
    ax.legend(fontsize="small")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def plot_indices(runs, names, out, title="Mixing indices"):
    """The mixing indices (MIXING_INDICES) that any of the runs holds, one panel each."""
    groups = [as_group(r) for r in runs]
    shown = [c for c in MIXING_INDICES if any(g.series(c) is not None for g in groups)]
    if not shown:
        print(f"plot.py: {out.name}: no mixing index in the files, not drawn", file=sys.stderr)
        return False
    fig, axes = plt.subplots(len(shown), 1, figsize=(7, 2.4 * len(shown) + 0.6), sharex=True, squeeze=False)
    for ax, column in zip(axes[:, 0], shown):
        for k, (group, name) in enumerate(zip(groups, names)):
            draw_series(ax, group, column, colour=f"C{k}", label=name + members_note(group))
        ax.set_ylabel(MIXING_INDICES[column])
        ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize="small")
    axes[-1, 0].set_xlabel("t [s]")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return True


def bar_at(run, t):
    """Lower-left (x, y) and size of the bar at time t, or None."""
    bar = run.scene.get("stirrer")
    if bar is None:
        return None
    x = bar["start"][0]
    if run.bar_x is not None and len(run.bar_x[0]) > 0:
        x = float(np.interp(t, *run.bar_x))
    return (x, bar["start"][1]), bar["size"]


def plot_particles(run, times, out, suptitle=None):
    domain = run.scene["domain"]
    lo, hi = domain["min"], domain["max"]
    radii = run.scene["particles"]
    rmin, rmax = radii.get("radius_min", 0), radii.get("radius_max", 0)
    shown = []
    for t in times:  # each snapshot once: times past the run's end all map to its last one
        snap = run.snapshot(t)
        if all(snap[0] != s[0] for s in shown):
            shown.append(snap)
    if not rmax > 0:  # a bed from a CSV file: take the range from the data
        rmin = min(r.min() for _, _, r in shown)
        rmax = max(r.max() for _, _, r in shown)
    norm = plt.Normalize(1000 * rmin, 1000 * rmax)
    width = hi[0] - lo[0]
    # Only the bed's part of the box: up to the highest particle top, with a margin.
    top = max(float((x[:, 1] + r).max()) for _, x, r in shown)
    y_hi = min(hi[1], top + 0.1 * width)
    y_hi = max(y_hi, top + 0.02 * width)  # an open top: particles above the box stay in view
    panel = 3.0  # inches per panel width; the height follows the bed's aspect ratio
    fig, axes = plt.subplots(1, len(shown), figsize=(panel * len(shown) + 1.2, panel * (y_hi - lo[1]) / width + 1.2),
                             squeeze=False, sharey=True, layout="constrained")
    h_pb = run.series.get("H_PB")
    for ax, (t, x, r) in zip(axes[0], shown):
        order = np.argsort(-x[:, 2])  # projection along z: the nearer particles (small z) on top
        circles = EllipseCollection(2 * r[order], 2 * r[order], np.zeros(len(r)), units="xy",
                                    offsets=x[order, :2], transOffset=ax.transData, cmap="viridis", norm=norm,
                                    edgecolors="k", linewidths=0.2)
        circles.set_array(1000 * r[order])
        ax.add_collection(circles)
        ax.add_patch(Rectangle((lo[0], lo[1]), width, hi[1] - lo[1], fill=False, lw=1))
        bar = bar_at(run, t)
        if bar is not None:
            ax.add_patch(Rectangle(bar[0], *bar[1], color="0.5", alpha=0.7))
        title = f"t = {t:g} s"
        if h_pb is not None:  # the dashed line: H_PB above the floor
            h = float(np.interp(t, *h_pb))
            ax.axhline(lo[1] + h, color="r", ls="--", lw=0.8)
            title += f", $H_{{PB}}$ = {100 * h:.1f} cm"
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], y_hi)
        ax.set_aspect("equal")
        ax.set_title(title, fontsize="medium")
        ax.set_xlabel("x [m]")
    axes[0][0].set_ylabel("y [m]")
    fig.colorbar(circles, ax=axes[0].tolist(), label="radius [mm]", shrink=0.8)
    fig.suptitle(suptitle or run.path.stem)
    fig.savefig(out, dpi=120)
    plt.close(fig)


def scene_value(run, key):
    """A scene key's value in a run's stored scene (None when absent)."""
    return flatten(run.scene).get(key)


def straight_line(x, y, sem):
    """y = slope x + intercept by least squares, weighted by 1/sem^2 when every point has an
    error bar, else unweighted. The parameters' errors: weighted, from the error bars, scaled
    by the reduced chi^2 when the points scatter more than their bars say (max(1, chi^2/(n-2)):
    a standard error of three members is itself uncertain by half); unweighted, from the
    residuals. Returns slope, its error, intercept, its error, R^2 (of the weighted residuals
    when weighted), whether it was weighted, and chi^2 per degree of freedom (weighted only)."""
    weighted = sem is not None and all(e is not None and e > 0 for e in sem)
    w = 1 / np.asarray(sem, float) ** 2 if weighted else np.ones(len(x))
    design = np.column_stack([x, np.ones(len(x))])
    normal = design.T @ (design * w[:, None])
    slope, intercept = np.linalg.solve(normal, design.T @ (w * y))
    residual = y - (slope * x + intercept)
    y_mean = np.sum(w * y) / np.sum(w)
    total = np.sum(w * (y - y_mean) ** 2)
    r2 = 1 - np.sum(w * residual ** 2) / total if total > 0 else float("nan")
    covariance = np.linalg.inv(normal)
    dof = len(x) - 2
    chi2_per_dof = float(np.sum(w * residual ** 2) / dof) if weighted and dof > 0 else float("nan")
    if weighted:
        covariance *= max(1.0, chi2_per_dof) if dof > 0 else 1.0
    else:
        covariance *= residual @ residual / dof if dof > 0 else float("nan")
    return slope, np.sqrt(covariance[0, 0]), intercept, np.sqrt(covariance[1, 1]), r2, weighted, chi2_per_dof


def plot_fit(runs, key, out, title=None):
    """P_B against a scene key with its straight line (Fig. 6): error bars of one standard error
    of the members' mean, the line weighted by them."""
    points = []
    for r in runs:
        group = as_group(r)
        p_b, sem = group.p_b()
        if p_b is not None:
            points.append((float(scene_value(group, key)), p_b, sem))
    points.sort(key=lambda p: p[0])
    if len(points) < 2:
        print(f"plot.py: {out.name}: fewer than two runs with P_B, no fit", file=sys.stderr)
        return None
    x = np.array([p[0] for p in points])
    y = np.array([p[1] for p in points])
    sem = [p[2] for p in points]
    slope, slope_se, intercept, intercept_se, r2, weighted, chi2_per_dof = straight_line(x, y, sem)
    fig, ax = plt.subplots(figsize=(6, 4))
    if any(e is not None for e in sem):
        ax.errorbar(x, y, yerr=[e or 0 for e in sem], fmt="o", capsize=3, label="mean ± standard error")
    else:
        ax.plot(x, y, "o", label="runs")
    xs = np.linspace(x.min(), x.max(), 50)
    what = "weighted least squares" if weighted else "least squares"
    ax.plot(xs, slope * xs + intercept, "-",
            label=f"{what}: ({slope:.3g} ± {slope_se:.2g}) x + {intercept:.3g}, $R^2$ = {r2:.3f}")
    ax.set_xlabel(key)
    ax.set_ylabel(r"$P_B$ [cm/s]")
    ax.set_title(title or f"P_B against {key}")
    ax.grid(alpha=0.3)
    ax.legend(fontsize="small")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)
    fit = out.with_name(out.stem + "_fit.csv")
    fit.write_text("key,slope_cm_s_per_unit,slope_se,intercept_cm_s,intercept_se,r2,weighted,chi2_per_dof,runs\n"
                   f"{key},{slope:.8g},{slope_se:.8g},{intercept:.8g},{intercept_se:.8g},{r2:.8g},"
                   f"{int(weighted)},{chi2_per_dof:.8g},{len(x)}\n")
    return fit


def write_table(runs, row_key, column_key, out_stem, title=None):
    """P_B [cm/s] with one row per value of row_key and one column per value of column_key
    (Table 2), mean ± standard error with ensembles; with two columns, also their relative
    difference (with its error from both)."""
    cells = {}
    for r in runs:
        group = as_group(r)
        p_b, sem = group.p_b()
        if p_b is not None:
            cells[(scene_value(group, row_key), scene_value(group, column_key))] = (p_b, sem)
    rows = sorted({k[0] for k in cells}, key=lambda v: (str(type(v)), v))
    cols = sorted({k[1] for k in cells}, key=lambda v: (str(type(v)), v))

    def show(cell):
        if cell is None:
            return ""
        return f"{cell[0]:.4g}" + (f" ± {cell[1]:.2g}" if cell[1] is not None else "")

    header = [row_key] + [f"P_B [cm/s], {column_key} = {c}" for c in cols]
    if len(cols) == 2:
        header.append(f"({cols[1]} - {cols[0]}) / {cols[0]} [%]")
    lines = []
    for rv in rows:
        vals = [cells.get((rv, c)) for c in cols]
        line = [str(rv)] + [show(v) for v in vals]
        if len(cols) == 2:
            if None not in vals and vals[0][0]:
                (a, ea), (b, eb) = vals
                text = f"{100 * (b - a) / a:+.2f}"
                if ea is not None and eb is not None:  # the ratio's error, first order
                    text += f" ± {100 * (b / a) * np.hypot(ea / a, eb / b):.2g}"
                line.append(text)
            else:
                line.append("")
        lines.append(line)
    csv_path = out_stem.with_suffix(".csv")
    csv_path.write_text("\n".join(",".join(f'"{c}"' if "," in c else c for c in row) for row in [header] + lines) + "\n")
    md = out_stem.with_suffix(".md")
    text = (f"**{title}**\n\n" if title else "") + "| " + " | ".join(header) + " |\n|" + "---|" * len(header) + "\n"
    text += "".join("| " + " | ".join(row) + " |\n" for row in lines)
    md.write_text(text)
    return csv_path, md


def from_manifest(path, out):
    """The figures a `granmix study` manifest asks for; returns the files written."""
    path = pathlib.Path(path)
    with open(path, "rb") as f:
        manifest = tomllib.load(f)
    here = path.parent
    files = {name: [f] if isinstance(f, str) else list(f) for name, f in manifest.get("runs", {}).items()}
    summary_rows = {}
    summary = manifest.get("summary")
    if summary and (here / summary).exists():
        with open(here / summary, newline="") as f:
            summary_rows = {row["run"]: row for row in csv.DictReader(f)}
    settings = manifest.get("settings", {})
    loaded = {}

    def load(file):
        if file not in loaded:
            loaded[file] = Run(here / file)
        return loaded[file]

    def group(name):
        if name not in files or not files[name]:
            print(f"plot.py: run {name} did not finish, left out", file=sys.stderr)
            return None
        row = summary_rows.get(settings.get(name, name))
        return Group(name, [load(f) for f in files[name]], row)

    figures = manifest.get("figure", [])
    if not figures:  # no figures asked for: every setting's Pi and <Y>
        names = list(settings) or list(files)
        figures = [{"name": "pi", "kind": "pi", "runs": names}, {"name": "Y", "kind": "Y", "runs": names}]
    written = []
    for fig in figures:
        runs = [r for r in (group(n) for n in fig["runs"]) if r is not None]
        if not runs:
            print(f"plot.py: {fig['name']}: none of its runs finished, not drawn", file=sys.stderr)
            continue
        target = out / f"{fig['name']}.png"
        title = fig.get("title")
        kind = fig["kind"]
        if kind == "pi":
            plot_pi(runs, labels(runs), target, title or "Mixing parameter")
        elif kind == "Y":
            plot_y(runs, labels(runs), target, fig.get("columns") or ("small", "large", "all"),
                   title or "Normalised mean height by particle size")
        elif kind == "lacey":
            plot_column(runs, labels(runs), "Lacey", target, MIXING_INDICES["Lacey"], title or "Lacey's mixing index")
        elif kind == "series":
            plot_column(runs, labels(runs), fig["column"], target, None, title)
        elif kind == "fit":
            fit = plot_fit(runs, fig["x"], target, title)
            if fit is None:
                continue
            written.append(fit)
        elif kind == "particles":
            first = runs[0].members[0]
            times = fig.get("times") or [t for t, _ in first.snapshots][:: max(1, len(first.snapshots) // 3)]
            plot_particles(first, times, target, title)
        elif kind == "table":
            written.extend(write_table(runs, fig["row_key"], fig["column_key"], out / fig["name"], title))
            continue
        else:
            print(f"plot.py: {fig['name']}: unknown kind {kind}", file=sys.stderr)
            continue
        written.append(target)
    return written


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("files", nargs="*", help="granmix output files (.h5)")
    parser.add_argument("--manifest", help="figures.toml of `granmix study` (instead of files)")
    parser.add_argument("-o", "--out", required=True, help="folder for the PNGs (created)")
    parser.add_argument("--times", type=float, nargs="*",
                        help="times of the particle views [s] (nearest snapshot; default first, middle, last)")
    args = parser.parse_args(argv)
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    if args.manifest:
        written = from_manifest(args.manifest, out)
        print("wrote " + ", ".join(str(w) for w in written))
        return
    if not args.files:
        parser.error("give granmix output files, or --manifest")

    runs = [Run(p) for p in args.files]
    names = labels(runs)
    plot_pi(runs, names, out / "pi.png")
    plot_y(runs, names, out / "Y.png")
    written = ["pi.png", "Y.png"]
    if plot_indices(runs, names, out / "mixing.png"):
        written.append("mixing.png")
    stems = set()
    for k, run in enumerate(runs):
        if not run.snapshots:
            print(f"plot.py: {run.path}: no snapshots, no particle view", file=sys.stderr)
            continue
        times = args.times
        if not times:
            ts = [t for t, _ in run.snapshots]
            times = sorted({ts[0], ts[len(ts) // 2], ts[-1]})
        stem = run.path.stem if run.path.stem not in stems else f"{run.path.stem}_{k}"
        stems.add(stem)
        plot_particles(run, times, out / f"particles_{stem}.png")
        written.append(f"particles_{stem}.png")
    print("wrote " + ", ".join(str(out / w) for w in written))


if __name__ == "__main__":
    main()
