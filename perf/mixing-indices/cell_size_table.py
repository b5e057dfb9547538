#!/usr/bin/python3
"""Lacey's M against its sample cell size, for the snapshots of one granmix run.

    cell_size_table.py RUN.h5 --granmix build/apps/granmix [--cells 0.5 1 2 3 4 6] [--times 0 5]
                       [-o cell_size.md]

For each cell size (analysis.lacey_cell, in largest particle diameters) and each fraction
(volume, the default, and count) it runs `granmix analyze COPY --lacey-cell C --lacey-fraction F`
on a copy of RUN.h5 and reads /analysis/Lacey at the chosen snapshot times; the same on a
second copy whose radii are dealt out at random over the positions of every snapshot (a random
mixture of the same bed: the value M reads for "random" at that cell size), and on a third whose
radii are dealt out by height, the smallest lowest (the segregated state: M's "0" at that cell
size, above 0 where cells straddle the interface). The cells per axis
and the mean number of particles per counted cell (n) are recounted here from the scene's
domain, as granmix cuts it (floor(extent / (C 2 r_max)) cells per axis, at least
analysis.lacey_min_count particles per counted cell). Writes a Markdown table.
"""
import argparse
import math
import pathlib
import shutil
import subprocess
import sys
import tempfile
import tomllib

import h5py
import numpy as np


def lacey_series(granmix, path, cell, fraction):
    """/analysis t and Lacey of path after granmix analyze with these Lacey keys."""
    subprocess.run(["nice", "-n", "19", granmix, "analyze", str(path), "--lacey-cell", str(cell), "--lacey-fraction",
                    fraction], check=True, stdout=subprocess.DEVNULL)
    with h5py.File(path, "r") as f:
        return f["analysis/t"][()], f["analysis/Lacey"][()]


def shuffled_copy(source, target, seed):
    """A copy of source with each snapshot's radii permuted at random over its particles."""
    shutil.copyfile(source, target)
    rng = np.random.default_rng(seed)
    with h5py.File(target, "r+") as f:
        for name in sorted(f["snapshots"]):
            r = f["snapshots"][name]["r"]
            r[...] = rng.permutation(r[()])


def layered_copy(source, target):
    """A copy of source with each snapshot's radii dealt out by height: the smallest to the
    lowest centres (the fully segregated state of the same bed and positions)."""
    shutil.copyfile(source, target)
    with h5py.File(target, "r+") as f:
        for name in sorted(f["snapshots"]):
            g = f["snapshots"][name]
            r, y = g["r"][()], g["x"][()][:, 1]
            layered = np.empty_like(r)
            layered[np.argsort(y, kind="stable")] = np.sort(r)
            g["r"][...] = layered


def grid_counts(path, t, cell, min_count):
    """Cells per axis and the mean particles per counted cell at the snapshot nearest t."""
    with h5py.File(path, "r") as f:
        scene = tomllib.loads(f.attrs["scene"])
        lo, hi = np.array(scene["domain"]["min"]), np.array(scene["domain"]["max"])
        edge = cell * 2 * scene["particles"]["radius_max"]
        n = np.maximum(1, np.floor((hi - lo) / edge)).astype(int)
        name = min(f["snapshots"], key=lambda s: abs(float(f["snapshots"][s].attrs["t"]) - t))
        x = f["snapshots"][name]["x"][()]
    index = np.clip(np.floor((x - lo) / ((hi - lo) / n)).astype(int), 0, n - 1)
    _, counts = np.unique(index, axis=0, return_counts=True)
    counted = counts[counts >= min_count]
    return n, (counted.mean() if len(counted) else math.nan), len(counted)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("run")
    parser.add_argument("--granmix", required=True)
    parser.add_argument("--cells", type=float, nargs="+", default=[0.5, 1, 1.5, 2, 3, 4, 6])
    parser.add_argument("--times", type=float, nargs="+", default=[0, 5])
    parser.add_argument("--seed", type=int, default=29)
    parser.add_argument("-o", "--out", default="-")
    args = parser.parse_args()
    with h5py.File(args.run, "r") as f:
        min_count = tomllib.loads(f.attrs["scene"])["analysis"].get("lacey_min_count", 5)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        copy, shuffled, layered = (pathlib.Path(tmp) / f"{name}.h5" for name in ("run", "shuffled", "layered"))
        shutil.copyfile(args.run, copy)
        shuffled_copy(args.run, shuffled, args.seed)
        layered_copy(args.run, layered)
        for cell in args.cells:
            n_axis, n_mean, cells = grid_counts(args.run, args.times[0], cell, min_count)
            row = [f"{cell:g}", "x".join(str(k) for k in n_axis), f"{cells}", f"{n_mean:.1f}"]
            for fraction in ("volume", "count"):
                t, m = lacey_series(args.granmix, copy, cell, fraction)
                _, m_random = lacey_series(args.granmix, shuffled, cell, fraction)
                _, m_layered = lacey_series(args.granmix, layered, cell, fraction)
                for wanted in args.times:
                    k = int(np.argmin(np.abs(t - wanted)))
                    row.append(f"{m[k]:.3f}")
                k = int(np.argmin(np.abs(t - args.times[0])))
                row.append(f"{m_random[k]:.3f}")
                row.append(f"{m_layered[k]:.3f}")
            rows.append(row)
    times = [f"t = {t:g} s" for t in args.times]
    header = (["cell [2 r_max]", "cells x*y*z", f"cells counted (t = {args.times[0]:g} s)", "n"] +
              [f"M by volume, {t}" for t in times] + ["by volume, radii shuffled", "by volume, radii layered"] +
              [f"M by count, {t}" for t in times] + ["by count, radii shuffled", "by count, radii layered"])
    text = "| " + " | ".join(header) + " |\n|" + "---|" * len(header) + "\n"
    text += "".join("| " + " | ".join(r) + " |\n" for r in rows)
    if args.out == "-":
        sys.stdout.write(text)
    else:
        pathlib.Path(args.out).write_text(text)


if __name__ == "__main__":
    main()
