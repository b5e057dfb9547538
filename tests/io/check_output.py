"""Independent check of a granmix output file and its XDMF sidecar, with h5py and
xml.etree (no granmix code): names, shapes, dtypes, chunking, sorted ids, attributes, and that
every XDMF data reference points at an existing dataset of the stated shape.

usage: check_output.py FILE.h5 --snapshots K --particles N --rows R [--synthetic]
--synthetic also checks the values the C++ tests write (see io_test_support.cpp)."""
import argparse
import os
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np

COLUMNS = ["t", "kinetic_energy", "rotational_energy", "max_overlap_ratio", "bar_x"]
problems = []


def check(ok, message):
    if not ok:
        problems.append(message)
    return ok


def check_root(f):
    for name in ("scene", "granmix_version", "backend"):
        check(isinstance(f.attrs.get(name), str), f"root attribute {name} is not a str: {f.attrs.get(name)!r}")
    check(isinstance(f.attrs.get("threads"), np.integer), "root attribute threads is not an integer")
    check(isinstance(f.attrs.get("dt"), np.floating), "root attribute dt is not a float")


def check_timeseries(f, rows, synthetic):
    ts = f["timeseries"]
    for name in COLUMNS:
        if not check(name in ts, f"/timeseries/{name} missing"):
            continue
        d = ts[name]
        check(d.dtype == np.float64, f"/timeseries/{name} dtype {d.dtype}")
        check(d.shape == (rows,), f"/timeseries/{name} shape {d.shape}, expected ({rows},)")
        check(d.chunks is not None, f"/timeseries/{name} is not chunked")
        check(d.maxshape == (None,), f"/timeseries/{name} maxshape {d.maxshape}")
    lengths = {ts[name].shape for name in ts}
    check(len(lengths) <= 1, f"timeseries columns differ in length: {lengths}")
    if synthetic and rows > 0:
        i = np.arange(rows, dtype=np.float64)
        check(np.array_equal(ts["t"][:], 0.25 * i), "/timeseries/t values")
        check(np.array_equal(ts["kinetic_energy"][:], i * i), "/timeseries/kinetic_energy values")
        check(np.array_equal(ts["bar_x"][:], -i), "/timeseries/bar_x values")


def check_snapshot(g, name, n, index, synthetic):
    for field, shape, dtype in (("x", (n, 3), np.float64), ("v", (n, 3), np.float64), ("w", (n, 3), np.float64),
                                ("r", (n,), np.float64), ("id", (n,), np.int64)):
        if check(field in g, f"{name}/{field} missing"):
            check(g[field].shape == shape, f"{name}/{field} shape {g[field].shape}, expected {shape}")
            check(g[field].dtype == dtype, f"{name}/{field} dtype {g[field].dtype}")
    check(isinstance(g.attrs.get("t"), np.floating), f"{name} attribute t missing or not a float")
    if problems:
        return
    ids = g["id"][:]
    check(np.all(np.diff(ids) > 0), f"{name}/id not strictly increasing")
    if synthetic:
        s = float(index)
        k = (ids - 11) // 3
        check(np.array_equal(3 * k + 11, ids), f"{name}/id not of the synthetic form 3k+11")
        k = k.astype(np.float64)
        expect_x = np.stack([k + 0.125 * s, 2 * k, -3 * k], axis=1)
        expect_v = np.stack([-k, np.full_like(k, s), 0.5 * k], axis=1)
        expect_w = np.stack([0.25 * k, np.full_like(k, -s), np.ones_like(k)], axis=1)
        check(np.array_equal(g["x"][:], expect_x), f"{name}/x values (row-major, sorted by id)")
        check(np.array_equal(g["v"][:], expect_v), f"{name}/v values")
        check(np.array_equal(g["w"][:], expect_w), f"{name}/w values")
        check(np.array_equal(g["r"][:], 0.001 * (1 + (k % 3))), f"{name}/r values")
        check(g.attrs["t"] == 0.5 * s, f"{name} attribute t = {g.attrs['t']}")


def check_xdmf(h5_path, f, names):
    xdmf_path = os.path.splitext(h5_path)[0] + ".xdmf"
    if not check(os.path.exists(xdmf_path), f"{xdmf_path} missing"):
        return
    root = ET.parse(xdmf_path).getroot()  # raises on malformed XML
    check(root.tag == "Xdmf", f"XDMF root is {root.tag}")
    collection = root.find("Domain/Grid")
    if not check(collection is not None and collection.get("CollectionType") == "Temporal", "no temporal collection"):
        return
    grids = collection.findall("Grid")
    check([g.get("Name") for g in grids] == names, f"XDMF grids {[g.get('Name') for g in grids]}, expected {names}")
    for grid in grids:
        name = grid.get("Name")
        group = f["snapshots"].get(name)
        if not check(group is not None, f"XDMF grid {name} has no snapshot"):
            continue
        check(float(grid.find("Time").get("Value")) == group.attrs["t"], f"XDMF {name} time")
        topo = grid.find("Topology")
        check(topo.get("TopologyType") == "Polyvertex", f"XDMF {name} topology {topo.get('TopologyType')}")
        check(int(topo.get("NumberOfElements")) == group["id"].shape[0], f"XDMF {name} element count")
        attributes = {a.get("Name"): a for a in grid.findall("Attribute")}
        check(sorted(attributes) == ["id", "radius", "velocity", "w"], f"XDMF {name} attributes {sorted(attributes)}")
        check(attributes.get("velocity") is not None and attributes["velocity"].get("AttributeType") == "Vector",
              f"XDMF {name} velocity is not a Vector")
        items = grid.findall("Geometry/DataItem") + grid.findall("Attribute/DataItem")
        check(len(items) == 5, f"XDMF {name} has {len(items)} data items")
        for item in items:
            file_name, _, dataset = item.text.strip().partition(":")
            check(file_name == os.path.basename(h5_path), f"XDMF reference {file_name!r} is not the bare h5 name")
            check(os.path.exists(os.path.join(os.path.dirname(xdmf_path), file_name)), f"XDMF file {file_name} missing")
            if not check(dataset in f, f"XDMF reference {dataset} missing in the h5 file"):
                continue
            dims = tuple(int(d) for d in item.get("Dimensions").split())
            check(dims == f[dataset].shape, f"XDMF {dataset} Dimensions {dims}, dataset {f[dataset].shape}")
            kind = {"f": "Float", "i": "Int"}[f[dataset].dtype.kind]
            check(item.get("NumberType") == kind and item.get("Precision") == "8", f"XDMF {dataset} number type")


def check_frames(h5_path, f):
    """The box and bar collections of the sidecar: one grid per snapshot recording the box, at its
    time, whose 8 corners are the box [PREFIX_lo, PREFIX_hi] the snapshot group records."""
    root = ET.parse(os.path.splitext(h5_path)[0] + ".xdmf").getroot()
    collections = {g.get("Name"): g for g in root.findall("Domain/Grid")}
    for prefix, topology, elements in (("box", "Polyline", 12), ("bar", "Hexahedron", 1)):
        recording = sorted(name for name, g in f["snapshots"].items() if prefix + "_lo" in g.attrs)
        collection = collections.get(prefix)
        if not recording:
            check(collection is None, f"XDMF has a {prefix} collection but no snapshot records {prefix}_lo")
            continue
        if not check(collection is not None and collection.get("CollectionType") == "Temporal",
                     f"XDMF has no temporal {prefix} collection"):
            continue
        grids = collection.findall("Grid")
        check([g.get("Name") for g in grids] == [f"{prefix}_{n}" for n in recording],
              f"XDMF {prefix} grids {[g.get('Name') for g in grids]}, snapshots {recording}")
        for grid in grids:
            group = f["snapshots"].get(grid.get("Name").partition("_")[2])
            if not check(group is not None, f"XDMF grid {grid.get('Name')} has no snapshot"):
                continue
            check(float(grid.find("Time").get("Value")) == group.attrs["t"], f"XDMF {grid.get('Name')} time")
            topo = grid.find("Topology")
            check(topo.get("TopologyType") == topology and int(topo.get("NumberOfElements")) == elements,
                  f"XDMF {grid.get('Name')} topology {topo.get('TopologyType')} x {topo.get('NumberOfElements')}")
            nodes = np.array(topo.find("DataItem").text.split(), dtype=int)
            check(nodes.size == elements * (2 if topology == "Polyline" else 8) and nodes.min() == 0 and nodes.max() == 7,
                  f"XDMF {grid.get('Name')} connectivity {nodes}")
            corners = np.array(grid.find("Geometry/DataItem").text.split(), dtype=float).reshape(8, 3)
            lo, hi = group.attrs[prefix + "_lo"], group.attrs[prefix + "_hi"]
            expected = {(x, y, z) for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])}
            check({tuple(c) for c in corners} == expected, f"XDMF {grid.get('Name')} corners {corners} for {lo}, {hi}")
            if topology == "Polyline":  # every edge joins two corners that differ along one axis
                for a, b in nodes.reshape(12, 2):
                    check(np.count_nonzero(corners[a] != corners[b]) == 1, f"XDMF {grid.get('Name')} edge {a}-{b}")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("h5")
    parser.add_argument("--snapshots", type=int, required=True)
    parser.add_argument("--particles", type=int, required=True)
    parser.add_argument("--rows", type=int, required=True)
    parser.add_argument("--synthetic", action="store_true")
    args = parser.parse_args()
    with h5py.File(args.h5, "r") as f:
        check_root(f)
        check_timeseries(f, args.rows, args.synthetic)
        names = [f"{i:06d}" for i in range(args.snapshots)]
        check(sorted(f["snapshots"].keys()) == names, f"snapshots {sorted(f['snapshots'].keys())}, expected {names}")
        for i, name in enumerate(names):
            if name in f["snapshots"]:
                check_snapshot(f["snapshots"][name], name, args.particles, i, args.synthetic)
        check_xdmf(args.h5, f, names)
        check_frames(args.h5, f)
    for p in problems:
        print("check_output.py:", p, file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
