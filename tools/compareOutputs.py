#!/usr/bin/python3
"""Compares two trees of run outputs file by file, to the last bit.

    tools/compareOutputs.py BEFORE AFTER [--show N]

For a change that must not change any result (a refactoring): run the same cases, or the test
suite with TMPDIR pointing at BEFORE and then at AFTER, on the two builds, and compare. Restart
files, .dat series, XDMF indices, STL and text are compared byte for byte; HDF5 files dataset by
dataset and attribute by attribute, bit for bit (their bytes hold creation times). Logs (files
named log*, *.log) hold timings and are skipped. Exit status 1 when a file differs or is gone
after; files only after (new tests, new outputs) are listed, not counted against it.
"""
import hashlib
import os
import sys

import h5py
import numpy as np

SKIP_NAMES = ("log",)
SKIP_SUFFIXES = (".log", ".png", ".pyc")


def skipped(rel):
    name = os.path.basename(rel)
    return name.startswith(SKIP_NAMES) or name.endswith(SKIP_SUFFIXES) or "/processor" in rel


def files(root):
    out = {}
    for d, _, names in os.walk(root):
        for n in names:
            p = os.path.join(d, n)
            rel = os.path.relpath(p, root)
            if not skipped(rel) and os.path.isfile(p):
                out[rel] = p
    return out


def h5_items(path):
    """{name: (bytes of data, sorted attributes)} of every dataset and group in the file."""
    items = {}

    def visit(name, obj):
        attrs = tuple(sorted((k, np.asarray(v).tobytes()) for k, v in obj.attrs.items()))
        data = obj[()].tobytes() if isinstance(obj, h5py.Dataset) else b""
        items[name] = (hashlib.sha1(data).hexdigest(), attrs)

    with h5py.File(path, "r") as f:
        visit("/", f)
        f.visititems(visit)
    return items


def same(a, b):
    if a.endswith(".h5"):
        try:
            return h5_items(a) == h5_items(b)
        except OSError:
            pass  # not readable as HDF5 (a half-written file): compare bytes
    with open(a, "rb") as fa, open(b, "rb") as fb:
        return fa.read() == fb.read()


def main():
    args, show = sys.argv[1:], 20
    if "--show" in args:
        k = args.index("--show")
        show = int(args[k + 1])
        del args[k:k + 2]
    if len(args) != 2:
        sys.exit(__doc__)
    before, after = files(args[0]), files(args[1])
    differ = [r for r in sorted(set(before) & set(after)) if not same(before[r], after[r])]
    only_before = sorted(set(before) - set(after))
    only_after = sorted(set(after) - set(before))
    for title, rows in (("differ", differ), ("only in " + args[0], only_before),
                        ("only in " + args[1], only_after)):
        for r in rows[:show]:
            print(f"{title}: {r}")
        if len(rows) > show:
            print(f"{title}: ... and {len(rows) - show} more")
    print(f"{len(set(before) & set(after))} files compared: {len(differ)} differ, "
          f"{len(only_before)} only before, {len(only_after)} only after")
    return 1 if differ or only_before else 0


if __name__ == "__main__":
    sys.exit(main())
