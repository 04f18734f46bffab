#!/usr/bin/python3
"""Compares the heaps of shapeHeap runs from their postProcessing/heap/0/heap.dat.

usage: compare.py PLOT.png SPHERE_RUN SHAPED_RUN [SHAPED_RUN ...]
Prints the angle of repose, height and packing of each heap (means over the last 0.2 s) and, for
each shaped run, whether its heap is steeper and looser than the spheres', as Cleary (2009,
section 3) argues. Draws angle and packing against time.
"""
import os
import sys

import numpy as np


def load(run):
    d = np.loadtxt(run + "/postProcessing/heap/0/heap.dat")
    return d[:, 0], d[:, 1], d[:, 4], d[:, 5]  # time, angle, height, packing


def settled(t, v):
    return float(np.mean(v[t >= t[-1] - 0.2 - 1e-9]))


plot, runs = sys.argv[1], sys.argv[2:]
data = {os.path.basename(r.rstrip("/")): load(r) for r in runs}
res = {n: (settled(t, a), settled(t, h), settled(t, p)) for n, (t, a, h, p) in data.items()}
print("%-8s %10s %10s %9s" % ("heap", "angle/deg", "height/mm", "packing"))
for n, (a, h, p) in res.items():
    print("%-8s %10.1f %10.1f %9.3f" % (n, a, 1e3 * h, p))
names = list(res)
for n in names[1:]:
    print("%s vs %s: steeper %s (%+.1f deg), looser %s (%+.3f)" % (
        n, names[0], "yes" if res[n][0] > res[names[0]][0] else "no", res[n][0] - res[names[0]][0],
        "yes" if res[n][2] < res[names[0]][2] else "no", res[n][2] - res[names[0]][2]))

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
fig, ax = plt.subplots(1, 2, figsize=(9, 3.5))
for n, (t, a, h, p) in data.items():
    ax[0].plot(t, a, label=n)
    ax[1].plot(t, p, label=n)
ax[0].set_xlabel("time / s"), ax[0].set_ylabel("heap angle / deg"), ax[0].legend()
ax[1].set_xlabel("time / s"), ax[1].set_ylabel("packing fraction (heap interior)")
fig.tight_layout()
fig.savefig(plot, dpi=120)
print("plot:", plot)
