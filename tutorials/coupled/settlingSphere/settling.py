"""Terminal velocity of the settlingSphere runs against Schiller-Naumann; plots settling.png.

    python3 settling.py RUNS_DIR     (RUNS_DIR/nu_<nu>/ as Allrun makes them)
"""
import glob
import math
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

D, RHO_P, RHO, G = 0.002, 2500.0, 1000.0, 9.81


def cd(re):
    return 0.44 if re >= 1000 else 24.0 / re * (1 + 0.15 * re ** 0.687)


def terminal(mu):
    weight = (RHO_P - RHO) * G * math.pi / 6 * D ** 3
    lo, hi = 0.0, 10.0
    for _ in range(200):
        v = 0.5 * (lo + hi)
        drag = math.pi / 8 * D * D * RHO * cd(RHO * v * D / mu) * v * v
        lo, hi = (lo, v) if drag > weight else (v, hi)
    return 0.5 * (lo + hi)


def rows(path):
    with open(path) as f:
        return [[float(x) for x in line.split()] for line in f if line.strip() and line[0] != "#"]


def main():
    runs = sorted(glob.glob(os.path.join(sys.argv[1], "nu_*")), key=lambda p: -float(p.split("_")[-1]))
    fig, ax = plt.subplots(figsize=(7, 4.5))
    print("%-8s %-8s %-14s %-14s %-14s" % ("nu", "Re", "SN v_t (m/s)", "slip (m/s)", "sphere (m/s)"))
    for run in runs:
        nu = float(run.split("_")[-1])
        vt = terminal(RHO * nu)
        track = rows(os.path.join(run, "postProcessing/sphere/0/particle_0.dat"))
        coupling = rows(os.path.join(run, "postProcessing/coupling/0/coupling.dat"))
        tail = coupling[len(coupling) * 9 // 10:]
        slip = sum(r[10] for r in tail) / len(tail)
        v = -track[-1][6]
        print("%-8g %-8.3g %-14.6g %-14.6g %-14.6g" % (nu, vt * D / nu, vt, slip, v))
        t = [r[0] for r in track]
        ax.plot(t, [-r[6] / vt for r in track], label="sphere, Re %.3g" % (vt * D / nu))
        ax.plot([r[0] for r in coupling], [r[10] / vt for r in coupling], "--",
                label="slip, Re %.3g" % (vt * D / nu))
    ax.axhline(1.0, color="k", lw=0.8)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("velocity / Schiller-Naumann terminal velocity")
    ax.set_ylim(0, 1.4)
    ax.legend(fontsize=8)
    fig.tight_layout()
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "settling.png")
    fig.savefig(out, dpi=120)
    print("wrote " + out)


if __name__ == "__main__":
    main()
