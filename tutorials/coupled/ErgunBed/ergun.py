"""Pressure gradient inside the ErgunBed bed against Ergun's equation; plots ergun.png.

    python3 ergun.py CASE_DIR
"""
import os
import re
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

D, RHO, MU = 0.002, 1000.0, 1e-3
WINDOWS = [(1e-3, 0.10, 0.15, "0.15"), (1e-2, 0.20, 0.25, "0.25"), (4e-2, 0.30, 0.35, "0.35")]


def ergun(eps, us):
    phi = 1 - eps
    return 150 * MU * phi * phi * us / (eps ** 3 * D * D) + 1.75 * RHO * phi * us * us / (eps ** 3 * D)


def scalar_field(path):
    s = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<scalar>\s*(\d+)\s*\(([^)]*)\)", s)
    return [float(x) for x in m.group(2).split()]


def main():
    case = sys.argv[1]
    probes = []
    for line in open(os.path.join(case, "postProcessing/bedPressure/0/p")):
        if line.strip() and not line.lstrip().startswith("#"):
            probes.append([float(x) for x in line.split()])
    rows = []
    print("%-10s %-6s %-8s %-16s %-16s %s" % ("Us (m/s)", "Re", "eps", "gradient (Pa/m)", "Ergun (Pa/m)", "diff"))
    for us, a, b, t in WINDOWS:
        w = [r for r in probes if a < r[0] < b]
        grad = RHO * sum(r[2] - r[1] for r in w) / len(w) / 0.015
        eps = scalar_field(os.path.join(case, t, "voidfraction"))
        e = sum(eps[6 * 16:10 * 16]) / 64
        rows.append((us, grad, e))
        print("%-10g %-6.3g %-8.4f %-16.1f %-16.1f %+.2f %%" % (us, RHO * us * D / MU, e, grad, ergun(e, us),
                                                            100 * (grad / ergun(e, us) - 1)))
    e = sum(r[2] for r in rows) / len(rows)
    us = [1e-3 * 1.05 ** k for k in range(80)]
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.loglog(us, [ergun(e, u) for u in us], "k-", label="Ergun, eps = %.3f" % e)
    ax.loglog([r[0] for r in rows], [r[1] for r in rows], "o", label="demFoam, inside the bed")
    ax.set_xlabel("superficial velocity (m/s)")
    ax.set_ylabel("pressure gradient (Pa/m)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(case, "ergun.png"), dpi=120)
    print("wrote " + os.path.join(case, "ergun.png"))


if __name__ == "__main__":
    main()
