#!/usr/bin/env python3
"""Net power of the ball mill: mean drive power after t_from (from postProcessing/power, the
wallForces function object) and the dissipation rate over the same span (postProcessing/energy),
printed; power against time drawn in power.png.

    power.py CASE_DIR [T_FROM]
"""
import sys
from pathlib import Path

import numpy as np


def load(path):
    with open(path) as f:
        names = f.readline().lstrip("#").split()
    data = np.loadtxt(path, ndmin=2)
    return {n: data[:, k] for k, n in enumerate(names)}


def main():
    case = Path(sys.argv[1])
    t_from = float(sys.argv[2]) if len(sys.argv) > 2 else 2.0
    wall = load(case / "postProcessing/power/0/mill.dat")
    energy = load(case / "postProcessing/energy/0/energy.dat")
    t, work = wall["time"], wall["work"]
    sel = t >= t_from
    if sel.sum() < 2:
        sys.exit(f"power.py: the run ends before t = {t_from} s")
    t0, t1 = t[sel][0], t[sel][-1]
    power = (work[sel][-1] - work[sel][0]) / (t1 - t0)
    te = energy["time"]
    dissip = (energy["dissipNormalDamping"] + energy["dissipTangentialDamping"]
              + energy["dissipFriction"] + energy["dissipRolling"])
    d0, d1 = np.interp([t0, t1], te, dissip)
    rate = (d1 - d0) / (t1 - t0)
    omega = wall["omega"][-1]
    torque = -np.mean(wall["torqueAxis"][sel])
    print(f"net power (drive, {t0:.2f}-{t1:.2f} s): {power:.3f} W "
          f"(mean torque {torque:.4f} N m at {omega:.3f} rad/s)")
    print(f"dissipation rate over the same span:    {rate:.3f} W "
          f"({100 * (power - rate) / rate:+.2f} %)")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("power.py: no matplotlib (apt-get install python3-matplotlib); no plot")
        return
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot(t, wall["meanPower"], lw=0.8, label="drive power (mean over 0.01 s)")
    ax.axhline(power, color="k", ls="--", lw=1, label=f"net power {power:.2f} W")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("power (W)")
    ax.legend(loc="lower right")
    fig.tight_layout()
    fig.savefig(case / "power.png", dpi=120)
    print(f"wrote {case / 'power.png'}")


if __name__ == "__main__":
    main()
