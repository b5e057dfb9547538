#!/usr/bin/python3
"""Whether two granmix output files hold bitwise the same run: every /timeseries column and
every snapshot's x, v, w, r, id (NaN equal to NaN). Exit 0 if so, 1 if not.

  /usr/bin/python3 perf/same_output.py A.h5 B.h5
"""
import sys

import h5py
import numpy as np


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    with h5py.File(sys.argv[1], "r") as a, h5py.File(sys.argv[2], "r") as b:
        differ = []
        if sorted(a["timeseries"]) != sorted(b["timeseries"]):
            differ.append("timeseries columns")
        for k in a["timeseries"]:
            if k in b["timeseries"] and not np.array_equal(a["timeseries"][k][()], b["timeseries"][k][()], equal_nan=True):
                differ.append("timeseries/" + k)
        if sorted(a["snapshots"]) != sorted(b["snapshots"]):
            differ.append("snapshot list")
        for s in a["snapshots"]:
            for d in ("x", "v", "w", "r", "id"):
                if s in b["snapshots"] and not np.array_equal(a["snapshots"][s][d][()], b["snapshots"][s][d][()]):
                    differ.append(f"snapshots/{s}/{d}")
        rows, snaps = len(a["timeseries/t"]), len(a["snapshots"])
    if differ:
        print("differ:", ", ".join(differ[:20]) + (" ..." if len(differ) > 20 else ""))
        sys.exit(1)
    print(f"identical: {rows} timeseries rows, {snaps} snapshots")


if __name__ == "__main__":
    main()
