#!/usr/bin/python3
"""Figures of granmix runs, after the paper's:

  pi.png                Pi(t) in cm/s (Fig. 4), one line per file, P_B in the legend
  Y.png                 <Y>(t) of small (solid), large (dashed) and all (dotted) particles
                        (Figs. 5, 7, 8)
  particles_<stem>.png  x-y projection of the particles at chosen times, drawn to scale and
                        coloured by radius, with the bar and H_PB (Fig. 2)

    plot.py RUN.h5 [RUN.h5 ...] -o DIR [--times 0 10 400]

Pi and <Y> come from /timeseries when the run recorded them there (finer), else from
/analysis (written by granmix's analysis::write_analysis). Several files share the line
plots; their legend names the scene parameters that differ between them (the file name when
none do). Needs h5py, numpy and matplotlib (Debian: /usr/bin/python3).
"""
import argparse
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

SERIES = ("Pi", "Y_small", "Y_large", "Y_all", "H_PB")


class Run:
    """What the figures need from one file."""

    def __init__(self, path):
        self.path = pathlib.Path(path)
        with h5py.File(self.path, "r") as f:
            self.scene = tomllib.loads(f.attrs["scene"])
            self.series = {}
            for name in SERIES:
                self.series[name] = self._column(f, name)
            summary = f.get("summary")
            self.p_b = float(summary.attrs["P_B"]) if summary is not None and "P_B" in summary.attrs else None
            self.snapshots = sorted((float(g.attrs["t"]), name) for name, g in f.get("snapshots", {}).items())
            ts = f.get("timeseries")
            self.bar_x = (ts["t"][()], ts["bar_x"][()]) if ts is not None and "bar_x" in ts else None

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
    differ = [k for k in keys if not k.startswith("output.") and len({repr(f.get(k)) for f in flat}) > 1]
    if not differ:
        return [r.path.stem for r in runs]

    def short(key):
        return key.split(".")[-1]

    return [", ".join(f"{short(k)} = {f.get(k)}" for k in differ[:3]) for f in flat]


def plot_pi(runs, names, out):
    fig, ax = plt.subplots(figsize=(7, 4))
    for run, name in zip(runs, names):
        s = run.series["Pi"]
        if s is None:
            print(f"plot.py: {run.path}: no Pi in /timeseries or /analysis (run the analysis first)", file=sys.stderr)
            continue
        label = name if run.p_b is None else f"{name} (P_B = {100 * run.p_b:.3g} cm/s)"
        ax.plot(s[0], 100 * s[1], label=label)
    ax.set_xlabel("t [s]")
    ax.set_ylabel(r"$\Pi$ [cm/s]")
    ax.set_title("Mixing parameter")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def plot_y(runs, names, out):
    fig, ax = plt.subplots(figsize=(8.5, 4))
    styles = {"Y_small": ("-", "small"), "Y_large": ("--", "large"), "Y_all": (":", "all")}
    for k, (run, name) in enumerate(zip(runs, names)):
        colour = f"C{k}"
        for column, (style, _) in styles.items():
            s = run.series[column]
            if s is not None:
                ax.plot(s[0], s[1], style, color=colour)
        ax.plot([], [], "-", color=colour, label=name)  # one legend entry per file
    for style, what in styles.values():
        ax.plot([], [], style, color="0.4", label=what)
    ax.set_xlabel("t [s]")
    ax.set_ylabel(r"$\langle Y \rangle = \langle y \rangle / H_{PB}$")
    ax.set_title("Normalised mean height by particle size")
    ax.grid(alpha=0.3)
    ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), fontsize="small")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def bar_at(run, t):
    """Lower-left (x, y) and size of the bar at time t, or None."""
    bar = run.scene.get("stirrer")
    if bar is None:
        return None
    x = bar["start"][0]
    if run.bar_x is not None and len(run.bar_x[0]) > 0:
        x = float(np.interp(t, *run.bar_x))
    return (x, bar["start"][1]), bar["size"]


def plot_particles(run, times, out):
    domain = run.scene["domain"]
    lo, hi = domain["min"], domain["max"]
    radii = run.scene["particles"]
    rmin, rmax = radii.get("radius_min", 0), radii.get("radius_max", 0)
    shown = [run.snapshot(t) for t in times]
    if not rmax > 0:  # a bed from a CSV file: take the range from the data
        rmin = min(r.min() for _, _, r in shown)
        rmax = max(r.max() for _, _, r in shown)
    norm = plt.Normalize(1000 * rmin, 1000 * rmax)
    width = hi[0] - lo[0]
    # Only the bed's part of the box: up to the highest particle top, with a margin.
    top = max(float((x[:, 1] + r).max()) for _, x, r in shown)
    y_hi = min(hi[1], top + 0.1 * width)
    panel = 3.0  # inches per panel width; the height follows the bed's aspect ratio
    fig, axes = plt.subplots(1, len(shown), figsize=(panel * len(shown) + 1.2, panel * (y_hi - lo[1]) / width + 1.2),
                             squeeze=False, sharey=True, layout="constrained")
    h_pb = run.series["H_PB"]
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
    fig.suptitle(run.path.stem)
    fig.savefig(out, dpi=120)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("files", nargs="+", help="granmix output files (.h5)")
    parser.add_argument("-o", "--out", required=True, help="folder for the PNGs (created)")
    parser.add_argument("--times", type=float, nargs="*",
                        help="times of the particle views [s] (nearest snapshot; default first, middle, last)")
    args = parser.parse_args(argv)
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    runs = [Run(p) for p in args.files]
    names = labels(runs)
    plot_pi(runs, names, out / "pi.png")
    plot_y(runs, names, out / "Y.png")
    written = ["pi.png", "Y.png"]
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
