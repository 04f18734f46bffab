#!/usr/bin/python3
"""Compares the heaps of two shapeHeap runs from their postProcessing/heap/0/heap.dat.

usage: compare.py SPHERE_RUN BLOCKY_RUN [PLOT.png]
Prints the angle of repose, height and packing of each heap (means over the last 0.2 s) and
whether the blocky heap is steeper and looser than the sphere heap, as Cleary (2009, section 3)
argues; exits with 1 if it is not. Draws angle and packing against time when a plot is asked.
"""
import sys

import numpy as np


def load(run):
    d = np.loadtxt(run + "/postProcessing/heap/0/heap.dat")
    return d[:, 0], d[:, 1], d[:, 4], d[:, 5]  # time, angle, height, packing


def settled(t, v):
    return float(np.mean(v[t >= t[-1] - 0.2 - 1e-9]))


runs = {"spheres": load(sys.argv[1]), "blocky": load(sys.argv[2])}
res = {}
print("%-8s %10s %10s %9s" % ("heap", "angle/deg", "height/mm", "packing"))
for name, (t, a, h, p) in runs.items():
    res[name] = (settled(t, a), settled(t, h), settled(t, p))
    print("%-8s %10.1f %10.1f %9.3f" % ((name,) + (res[name][0], 1e3 * res[name][1], res[name][2])))
steeper = res["blocky"][0] > res["spheres"][0]
looser = res["blocky"][2] < res["spheres"][2]
print("blocky heap steeper: %s, looser: %s" % ("yes" if steeper else "NO", "yes" if looser else "NO"))

if len(sys.argv) > 3:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(9, 3.5))
    for name, (t, a, h, p) in runs.items():
        ax[0].plot(t, a, label=name)
        ax[1].plot(t, p, label=name)
    ax[0].set_xlabel("time / s"), ax[0].set_ylabel("heap angle / deg"), ax[0].legend()
    ax[1].set_xlabel("time / s"), ax[1].set_ylabel("packing fraction (heap interior)")
    fig.tight_layout()
    fig.savefig(sys.argv[3], dpi=120)
    print("plot:", sys.argv[3])
sys.exit(0 if steeper and looser else 1)
