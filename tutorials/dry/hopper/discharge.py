#!/usr/bin/env python3
"""Hopper discharge: the steady mass flow rate (least-squares slope of the discharged mass
between 20 % and 70 % of the final amount, where the flow is steady) beside Beverloo's
correlation for a flat-bottomed silo, W = C rho_b sqrt(g) (D - k d)^(5/2) (C = 0.58, k = 1.5, bulk
density rho_b = 0.6 rho_p), and the same with Rose and Tanaka's factor for a conical hopper,
(tan theta)^-0.35 for a wall half-angle theta (a 45-degree dead zone); discharged mass against
time drawn in discharge.png, beside the residence time distribution of the bed's beads (the
residenceTime function) and the beads through the throat (the flowRate function).

    discharge.py CASE_DIR
"""
import sys
from pathlib import Path

import numpy as np

RHO_P, D_OUT, G, HALF_ANGLE = 2500.0, 0.025, 9.81, 30.0


def main():
    case = Path(sys.argv[1])
    data = np.loadtxt(case / "postProcessing/discharge/0/removed.dat", ndmin=2)
    t, d, m = data[:, 0], data[:, 2], data[:, 3]
    mass = np.cumsum(m)
    lo, hi = 0.2 * mass[-1], 0.7 * mass[-1]
    sel = (mass >= lo) & (mass <= hi)
    rate, _ = np.polyfit(t[sel], mass[sel], 1)
    dm = d.mean()
    beverloo = 0.58 * 0.6 * RHO_P * np.sqrt(G) * (D_OUT - 1.5 * dm) ** 2.5
    print(f"discharged {len(t)} beads, {mass[-1]:.4f} kg, from t = {t[0]:.3f} s to {t[-1]:.3f} s")
    print(f"steady discharge rate: {rate:.4f} kg/s "
          f"(fit over {t[sel][0]:.3f}-{t[sel][-1]:.3f} s)")
    hopper = beverloo * np.tan(np.radians(HALF_ANGLE)) ** -0.35
    print(f"Beverloo (C = 0.58, k = 1.5, bulk 0.6 rho_p, d = {1000 * dm:.2f} mm): "
          f"{beverloo:.4f} kg/s (measured/Beverloo = {rate / beverloo:.2f})")
    print(f"  with Rose-Tanaka's hopper factor for {HALF_ANGLE:.0f} degrees: {hopper:.4f} kg/s "
          f"(measured/that = {rate / hopper:.2f})")
    # the flowRate function at the throat, and the residence times of the bed's beads
    throat = np.loadtxt(case / "postProcessing/throat/0/flowRate.dat", ndmin=2)
    print(f"through the throat (flowRate): {throat[-1, 1]:.0f} beads, {throat[-1, 2]:.4f} kg")
    summary = np.loadtxt(case / "postProcessing/residence/0/summary.dat", ndmin=2)[0]
    print(f"residence from the gate's opening (residenceTime): {summary[0]:.0f} beads out, "
          f"mean {summary[1]:.3f} s, sigma_theta^2 {summary[3]:.3f}, "
          f"closed-vessel Peclet {summary[4]:.1f}, first out after {summary[6]:.3f} s, "
          f"last after {summary[7]:.3f} s")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("discharge.py: no matplotlib (apt-get install python3-matplotlib); no plot")
        return
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(10, 3.5))
    ax.plot(t, mass, lw=1.2, label="discharged (outlet records)")
    tt = np.array([t[sel][0], t[sel][-1]])
    ax.plot(tt, mass[sel][0] + rate * (tt - tt[0]), "k--", lw=1,
            label=f"steady rate {rate * 1000:.0f} g/s")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("mass discharged (kg)")
    ax.legend(loc="lower right")
    rtd = np.loadtxt(case / "postProcessing/residence/0/rtd.dat", ndmin=2)
    ax2.step(rtd[:, 0], rtd[:, 1], where="mid")
    ax2.set_xlabel("residence time from the gate's opening (s)")
    ax2.set_ylabel("E(t) (1/s)")
    fig.tight_layout()
    fig.savefig(case / "discharge.png", dpi=120)
    print(f"wrote {case / 'discharge.png'}")


if __name__ == "__main__":
    main()
