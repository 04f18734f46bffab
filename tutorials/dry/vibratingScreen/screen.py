#!/usr/bin/env python3
"""Vibrating screen: mass flows to undersize and oversize after t_from (steady feed), and the
partition curve - the share of each size class's mass that went to undersize - printed and drawn
in partition.png. Also checks the screen's geometry: nothing at or above the aperture passes.

    screen.py CASE_DIR [T_FROM] [APERTURE]
"""
import sys
from pathlib import Path

import numpy as np


def removed(case, name):
    data = np.loadtxt(case / f"postProcessing/{name}/0/removed.dat", ndmin=2)
    return data[:, 0], data[:, 2], data[:, 3]  # time, diameter, mass


def main():
    case = Path(sys.argv[1])
    t_from = float(sys.argv[2]) if len(sys.argv) > 2 else 1.0
    aperture = float(sys.argv[3]) if len(sys.argv) > 3 else 0.006
    tu, du, mu = removed(case, "undersize")
    to, do, mo = removed(case, "oversize")
    t_end = max(tu.max(), to.max())
    span = t_end - t_from
    under = mu[tu >= t_from].sum() / span
    over = mo[to >= t_from].sum() / span
    print(f"mass flow {t_from:.2f}-{t_end:.2f} s: undersize {under * 1000:.1f} g/s, "
          f"oversize {over * 1000:.1f} g/s (feed 150 g/s)")
    print(f"largest particle through the deck: {1000 * du.max():.3f} mm "
          f"(aperture {1000 * aperture:.1f} mm)")
    edges = np.arange(0.003, 0.0091, 0.001)
    print("size class (mm)   to undersize (mass %)")
    centres, shares = [], []
    for lo, hi in zip(edges[:-1], edges[1:]):
        u = mu[(du >= lo) & (du < hi)].sum()
        o = mo[(do >= lo) & (do < hi)].sum()
        if u + o == 0:
            continue
        centres.append(0.5 * (lo + hi) * 1000)
        shares.append(100 * u / (u + o))
        print(f"  {1000 * lo:.0f}-{1000 * hi:.0f}            {shares[-1]:5.1f}")
    # the partition function's reading of the same records (classes of 0.5 mm)
    summary = case / "postProcessing/screen/0/summary.dat"
    if summary.exists():
        s = np.loadtxt(summary, ndmin=2)[0]
        print(f"partition function: d50 {1000 * s[1]:.2f} mm, d75 {1000 * s[2]:.2f} mm, "
              f"Whiten alpha {s[5]:.2f}, d50c {1000 * s[6]:.2f} mm, C {s[7]:.2f}; "
              f"undersize recovery {100 * s[9]:.1f} %, efficiency {100 * s[11]:.1f} %")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("screen.py: no matplotlib (apt-get install python3-matplotlib); no plot")
        return
    fig, ax = plt.subplots(figsize=(5, 3.5))
    ax.plot(centres, shares, "o-")
    ax.axvline(1000 * aperture, color="k", ls="--", lw=1, label="aperture")
    ax.set_xlabel("particle size (mm)")
    ax.set_ylabel("to undersize (mass %)")
    ax.set_ylim(0, 100)
    ax.legend()
    fig.tight_layout()
    fig.savefig(case / "partition.png", dpi=120)
    print(f"wrote {case / 'partition.png'}")


if __name__ == "__main__":
    main()
