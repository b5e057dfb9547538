#!/usr/bin/python3
"""Whether two HDF5 files hold bitwise the same content: the same groups and datasets under
the same names, every dataset with the same dtype, shape and raw bytes (NaN equal to the same
NaN), every object (the root included) with the same attributes and attribute bytes. Only the
attributes named by --ignore PATH@NAME (e.g. /@threads) are left out; whether they differ is
printed. Exit 0 when the files are the same, 1 when not (the differences on stdout), 2 when a
file cannot be read.

  /usr/bin/python3 tests/app/same_file.py A.h5 B.h5 [--ignore /@threads ...]
"""
import sys

import h5py
import numpy as np


def raw(value):
    """The bytes of an attribute or dataset value, with its type."""
    if isinstance(value, bytes):
        return ("bytes", value)
    if isinstance(value, str):
        return ("str", value.encode())
    a = np.asarray(value)
    if a.dtype.kind == "O":
        return ("object", repr(a.tolist()).encode())
    return (str(a.dtype) + str(a.shape), a.tobytes())


def content(f):
    """path -> description of every object; (path, '@' + name) -> attribute bytes."""
    objects, attrs = {}, {}

    def visit(name, obj):
        path = "/" + name if name else "/"
        if isinstance(obj, h5py.Dataset):
            objects[path] = ("dataset", str(obj.dtype), obj.shape, raw(obj[()]))
        else:
            objects[path] = ("group",)
        for a in obj.attrs:
            attrs[path + "@" + a] = raw(obj.attrs[a])

    visit("", f)
    f.visititems(visit)
    return objects, attrs


def main():
    args = sys.argv[1:]
    ignore = set()
    files = []
    while args:
        a = args.pop(0)
        if a == "--ignore" and args:
            ignore.add(args.pop(0))
        else:
            files.append(a)
    if len(files) != 2:
        sys.exit(__doc__)
    try:
        with h5py.File(files[0], "r") as fa, h5py.File(files[1], "r") as fb:
            (oa, aa), (ob, ab) = content(fa), content(fb)
    except OSError as e:
        print(f"cannot read: {e}")
        sys.exit(2)
    differ = []
    for p in sorted(set(oa) | set(ob)):
        if p not in oa or p not in ob:
            differ.append(f"{p}: only in {'the first' if p in oa else 'the second'} file")
        elif oa[p] != ob[p]:
            differ.append(f"{p}: different {oa[p][0]}")
    for p in sorted(set(aa) | set(ab)):
        if p in ignore:
            if aa.get(p) != ab.get(p):
                print(f"(ignored: {p} differs)")
            continue
        if p not in aa or p not in ab:
            differ.append(f"{p}: attribute only in {'the first' if p in aa else 'the second'} file")
        elif aa[p] != ab[p]:
            differ.append(f"{p}: different attribute")
    for d in differ:
        print(d)
    print(f"{len(oa)} objects, {len(aa)} attributes: {'the same' if not differ else str(len(differ)) + ' differences'}")
    sys.exit(1 if differ else 0)


if __name__ == "__main__":
    main()
