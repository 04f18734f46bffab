#!/usr/bin/python3
"""Compare the two codes' runs of the rotating drum (bench/run_drum_compare.sh).

    bench/drum_analysis.py DIR            (needs numpy and h5py: Debian's /usr/bin/python3)

DIR is a problem written by bench/gen_drum.py and run by the driver; read from it:

    problem.json                   the numbers (density, drum, rotation, coefficients)
    liggghts/screen.txt            LIGGGHTS, timed run: thermo lines (step atoms ke erot com ncon)
    liggghts/screen.check.txt      LIGGGHTS, check run
    liggghts/dump.end              LIGGGHTS, positions at the end of the timed run
    dem/run.log, dem/particles/    DEMFoam, timed run: log and snapshots (the samples)
    check/run.log, check/particles DEMFoam, check run

and printed:

1. The damping as demRun computed it: Cn = 2 zeta sqrt(kn m*) and Ct = 2 zeta_t sqrt(kt 2/7 m*)
   from the dampingRatio and tangentialDampingRatio (zeta_t) of its start-up banner, against
   LIGGGHTS' gamman_abs and gammat_abs.
2. The equal-physics check: total kinetic energy (translational + rotational) of both codes at
   every check sample, and the relative difference.
3. The steady state of the timed run: at every sample, the angle of the charge's centre of mass
   from the downward vertical, in degrees, positive in the direction of rotation (the drum
   turns right-handed about +y, rpm > 0: positive = towards -x, the side where the wall moves
   up), and the total kinetic energy; mean and standard deviation over the samples at or after
   the warm-up step, per code.
4. Contacts at the end of the timed run, counted from the positions in the same way for both
   codes (pairs: centre distance < d; wall: distance to a cap, or to a facet of the drum as it
   has turned by then, < r; DEMFoam's analytic cylinder for its WALL=cylinder runs), beside each code's own
   count (LIGGGHTS compute contact/atom pairs, DEMFoam's log: pairs + wall touches).
"""
import glob
import json
import math
import os
import re
import sys

import h5py
import numpy as np


def lig_thermo(path):
    """Thermo rows of a LIGGGHTS screen file: dict step -> (ke, erot, comx, comy, comz, ncon)."""
    rows, on = {}, False
    if not os.path.exists(path):
        return rows
    for line in open(path):
        f = line.split()
        if f[:2] == ["Step", "Atoms"]:
            on = True
            continue
        if line.startswith("Loop time"):
            on = False
            continue
        if on and len(f) >= 8 and f[0].isdigit():
            rows[int(f[0])] = tuple(float(x) for x in f[2:8])
    return rows


def on_grid(step, every):
    """A DEMFoam output step moved to the sample grid when it is within 2 steps of it (its
    clock is a sum of time steps; gen_drum.py sets the intervals so that it is not needed)."""
    k = int(round(step / float(every))) * every
    return k if abs(step - k) <= 2 else step


def dem_snapshots(case, rho, every):
    """dict step -> (KE total, com x, com y, com z, positions, radii) from DEMFoam's snapshots."""
    out = {}
    for p in sorted(glob.glob(os.path.join(case, "particles", "particles_*.h5"))):
        with h5py.File(p, "r") as h:
            raw = int(h.attrs["step"])
            step = on_grid(raw, every)
            x = h["position"][...]
            v = h["velocity"][...]
            w = h["angularVelocity"][...]
            r = h["radius"][...]
        m = rho * 4.0 / 3.0 * math.pi * r ** 3
        ke = 0.5 * np.sum(m * np.sum(v * v, axis=1)) + 0.5 * np.sum(0.4 * m * r * r * np.sum(w * w, axis=1))
        com = (m[:, None] * x).sum(axis=0) / m.sum()
        out[step] = (float(ke), com[0], com[1], com[2], x, r, raw)
    return out


def dem_log(path, every=1):
    """DEMFoam log lines: dict step -> (contacts, KE); and the banner's coefficients."""
    rows, coeffs = {}, {}
    if not os.path.exists(path):
        return rows, coeffs
    for line in open(path):
        m = re.match(r"time \S+\s+steps (\d+).*contacts (\d+).*KE (\S+) J", line)
        if m:
            rows[on_grid(int(m.group(1)), every)] = (int(m.group(2)), float(m.group(3)))
        m = re.match(r"(\S+)-(\S+): linearSpringDashpot (.*)", line)
        if m:
            coeffs[(m.group(1), m.group(2))] = dict(kv.split("=") for kv in m.group(3).split())
    return rows, coeffs


def angle_deg(comx, comz, rpm):
    """Angle of the centre of mass from the downward vertical, positive in the sense of the
    rotation about +y (right-handed: -z turns towards -x)."""
    s = 1.0 if rpm > 0 else -1.0
    return math.degrees(math.atan2(-s * comx, -comz))


def lig_dump(path):
    x, r = [], []
    on = False
    for line in open(path):
        if line.startswith("ITEM: ATOMS"):
            on = True
            continue
        f = line.split()
        if on and len(f) >= 6:
            r.append(float(f[2]))
            x.append([float(f[3]), float(f[4]), float(f[5])])
    return np.array(x), np.array(r)


def count_pairs(x, r):
    n, total = len(x), 0
    for i0 in range(0, n, 512):
        xi = x[i0:i0 + 512]
        d2 = ((xi[:, None, :] - x[None, :, :]) ** 2).sum(axis=2)
        reach = (r[i0:i0 + 512, None] + r[None, :]) ** 2
        j = np.arange(n)[None, :]
        i = np.arange(i0, i0 + len(xi))[:, None]
        total += int(np.count_nonzero((d2 < reach) & (j > i)))
    return total


def count_wall(x, r, pj, t, wall):
    """Wall touches of spheres at x (radius r) with the drum at time t (turned by omega t):
    wall 'mesh' (the STL's facets) or 'cylinder' (DEMFoam's analytic cylinder)."""
    R, L, nseg = pj["R"], pj["L"], pj["segments"]
    caps = int(np.count_nonzero(x[:, 1] < r)) + int(np.count_nonzero(L - x[:, 1] < r))
    rho = np.hypot(x[:, 0], x[:, 2])
    if wall == "cylinder":
        return caps + int(np.count_nonzero(rho + r > R))
    # the facets of the 96-gon, in the drum's own frame: turning by alpha right-handed about +y
    # takes the angle u = atan2(z, x) of a body point to u - alpha
    alpha = pj["omega"] * t
    seg = 2.0 * math.pi / nseg
    u = np.mod(np.arctan2(x[:, 2], x[:, 0]) + alpha, 2.0 * math.pi)
    k0 = np.floor(u / seg)
    apo, half = R * math.cos(0.5 * seg), R * math.sin(0.5 * seg)
    shell = 0
    for dk in (-1, 0, 1):
        phi = (k0 + dk + 0.5) * seg
        dist = apo - rho * np.cos(u - phi)
        tang = rho * np.sin(u - phi)
        shell += int(np.count_nonzero((dist < r) & (np.abs(tang) <= half)))
    return caps + shell


def stats(v):
    v = np.asarray(v, dtype=float)
    return (float(v.mean()), float(v.std(ddof=1)) if len(v) > 1 else 0.0) if len(v) else (math.nan, math.nan)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    d = sys.argv[1]
    pj = json.load(open(os.path.join(d, "problem.json")))
    rho, rpm, dt = pj["rho"], pj["rpm"], pj["dt"]

    # 1. coefficients
    _, coeffs = dem_log(os.path.join(d, "dem", "run.log"))
    if coeffs:
        print("damping as demRun computed it (from its banner), against LIGGGHTS' gamman_abs / gammat_abs:")
        kind_of = {True: "grain-grain", False: "grain-wall"}
        for (a, b), c in sorted(coeffs.items()):
            kind = kind_of[a == b]
            meff = pj["meff"][kind]
            cn = 2.0 * float(c["dampingRatio"]) * math.sqrt(float(c["stiffness"]) * meff)
            ct = 2.0 * float(c["tangentialDampingRatio"]) * math.sqrt(float(c["tangentialStiffness"]) * 2.0 / 7.0 * meff)
            print("  %-12s (%s) zeta %.10g  Cn %.10g (LIGGGHTS %g, rel %.1e)  Ct %.10g (LIGGGHTS %g, rel %.1e)"
                  % (a + "-" + b, kind, float(c["dampingRatio"]), cn, pj["cn"], cn / pj["cn"] - 1,
                     ct, pj["ct"], ct / pj["ct"] - 1))

    # 2. equal-physics check
    lc = lig_thermo(os.path.join(d, "liggghts", "screen.check.txt"))
    dc = dem_snapshots(os.path.join(d, "check"), rho, pj["check_every"])
    dlog, _ = dem_log(os.path.join(d, "check", "run.log"), pj["check_every"])
    if lc and dc:
        print("\nequal-physics check: total kinetic energy from the identical start (J)")
        print("   step   t (ms)   LIGGGHTS            DEMFoam             DEMFoam/LIGGGHTS - 1")
        for s in sorted(set(lc) & set(dc)):
            kl = lc[s][0] + lc[s][1]
            kd = dc[s][0]
            rel = "%+.2e" % (kd / kl - 1) if kl > 0 else "-"
            print("  %5d   %6.2f   %.12e  %.12e  %s" % (s, 1e3 * s * dt, kl, kd, rel))
        worst = max((abs(dlog[s][1] / dc[s][0] - 1) for s in dlog if s in dc and dc[s][0] > 0), default=None)
        if worst is not None:
            print("  (DEMFoam's logged KE, 6 digits, agrees with the snapshots' to %.1e)" % worst)

    # 3. steady state
    lt = lig_thermo(os.path.join(d, "liggghts", "screen.txt"))
    dt_ = dem_snapshots(os.path.join(d, "dem"), rho, pj["sample"])
    warm = pj["warmup"]
    print("\nsamples of the timed run (angle: centre of mass from the downward vertical, degrees, "
          "positive in the direction of rotation; KE translational + rotational, J)")
    print("   step   t (s)   LIGGGHTS angle  KE           DEMFoam angle  KE")
    steps = sorted(set(lt) | set(dt_))
    la, lk, da, dk = [], [], [], []
    for s in steps:
        row = "  %6d  %6.3f" % (s, s * dt)
        if s in lt:
            a, k = angle_deg(lt[s][2], lt[s][4], rpm), lt[s][0] + lt[s][1]
            row += "   %8.3f      %.5e" % (a, k)
            if s >= warm and s > 0:
                la.append(a), lk.append(k)
        else:
            row += "   %8s      %11s" % ("-", "-")
        if s in dt_:
            a, k = angle_deg(dt_[s][1], dt_[s][3], rpm), dt_[s][0]
            row += "   %8.3f      %.5e" % (a, k)
            if dt_[s][6] != s:
                row += "   (DEMFoam's snapshot at step %d)" % dt_[s][6]
            if s >= warm and s > 0:
                da.append(a), dk.append(k)
        print(row + ("   (warm-up)" if s < warm else ""))
    (mla, sla), (mlk, slk), (mda, sda), (mdk, sdk) = stats(la), stats(lk), stats(da), stats(dk)
    print("\nsteady state over the samples from step %d on (mean +- standard deviation):" % warm)
    print("  LIGGGHTS  %2d samples  angle %7.3f +- %.3f deg  KE %.5e +- %.2e J" % (len(la), mla, sla, mlk, slk))
    print("  DEMFoam   %2d samples  angle %7.3f +- %.3f deg  KE %.5e +- %.2e J" % (len(da), mda, sda, mdk, sdk))
    if la and da:
        print("  DEMFoam - LIGGGHTS: angle %+.3f deg, KE %+.2f %%" % (mda - mla, 100 * (mdk / mlk - 1)))

    # 4. contacts at the end
    dump = os.path.join(d, "liggghts", "dump.end")
    last = max(dt_) if dt_ else None
    if os.path.exists(dump) and last is not None:
        xl, rl = lig_dump(dump)
        tl = max(lt) * dt if lt else pj["steps"] * dt
        xd, rd = dt_[last][4], dt_[last][5]
        pl, wl = count_pairs(xl, rl), count_wall(xl, rl, pj, tl, "mesh")     # LIGGGHTS: the STL
        pd, wd = count_pairs(xd, rd), count_wall(xd, rd, pj, last * dt, pj["wall"])
        dl, _ = dem_log(os.path.join(d, "dem", "run.log"), pj["sample"])
        own_l = "%d pairs" % round(lt[last][5] / 2) if last in lt else "? (no thermo line)"
        own_d = "%d (pairs + wall)" % dl[last][0] if last in dl else "? (no log line at that step)"
        print("\ncontacts at the end (step %d), counted from the positions: LIGGGHTS %d pairs + %d wall = %d;"
              "  DEMFoam %d pairs + %d wall = %d" % (last, pl, wl, pl + wl, pd, wd, pd + wd))
        print("  each code's own count: LIGGGHTS %s;  DEMFoam %s" % (own_l, own_d))


if __name__ == "__main__":
    main()
