#!/usr/bin/python3
"""Liner wear of the ball mill (the `wear` function): the volumes booked, how far the surface
moved, and the lifters' profile across the mill's middle at the first and the last record,
unwrapped as radius against angle in the mill's own frame (wear.png).

    wear.py CASE_DIR
"""
import math
import sys
from pathlib import Path

import numpy as np


def profile(file):
    """The section's segments as (angle in degrees, radius in mm) point pairs."""
    pts = [list(map(float, l.split())) for l in open(file) if l.strip() and l[0] != "#"]
    xyz = np.array(pts).reshape(-1, 2, 3)
    ang = np.degrees(np.arctan2(xyz[:, :, 2], xyz[:, :, 0]))
    rad = 1000 * np.hypot(xyz[:, :, 0], xyz[:, :, 2])
    return ang, rad


def main():
    case = Path(sys.argv[1])
    d = case / "postProcessing/wear/0"
    rows = np.loadtxt(d / "wear.dat", ndmin=2)
    t, abr, imp, moved = rows[-1, 0], rows[-1, 1], rows[-1, 2], rows[-1, 4]
    print(f"wear booked by {t:.2f} s: abrasion {abr * 1e9:.3f} mm^3, impact {imp * 1e9:.3f} mm^3 "
          f"(impact {100 * imp / (abr + imp):.0f} %); the surface moved {1000 * moved:.2f} mm "
          f"at most (x 1e7)")
    files = sorted(d.glob("mill_profile_*.dat"), key=lambda f: float(f.stem.split("_")[-1]))
    first, last = files[0], files[-1]
    a0, r0 = profile(first)
    a1, r1 = profile(last)
    # the lifters' height: the largest radial reach inward (smallest radius) of each profile
    print(f"lifter tops (least radius in the section): {r0.min():.2f} mm at "
          f"{first.stem.split('_')[-1]} s, {r1.min():.2f} mm at {last.stem.split('_')[-1]} s")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("wear.py: no matplotlib (apt-get install python3-matplotlib); no plot")
        return
    fig, ax = plt.subplots(figsize=(9, 3.5))
    for a, r, f, style in ((a0, r0, first, "k-"), (a1, r1, last, "r-")):
        for k in range(len(a)):
            if abs(a[k, 0] - a[k, 1]) < 90:  # skip the segment that wraps round +-180
                ax.plot(a[k], r[k], style, lw=1,
                        label=(f"t = {float(f.stem.split('_')[-1]):.1f} s" if k == 0 else None))
    ax.invert_yaxis()
    ax.set_xlabel("angle in the mill's frame (deg)")
    ax.set_ylabel("radius (mm)")
    ax.set_title("lifter profile across the mill's middle (wear x 1e7)")
    ax.legend(loc="lower right")
    fig.tight_layout()
    fig.savefig(case / "wear.png", dpi=120)
    print(f"wrote {case / 'wear.png'}")


if __name__ == "__main__":
    main()
