#!/usr/bin/python3
"""Single collisions with the drum's contact law, in both codes: are they the same equations?

    bench/drum_pair_check.py --out DIR [--demrun PATH] [--liggghts EXE] [--tangential-cap VALUE]

Eight collisions, each run by DEMFoam (bench/dem/drum.yaml.in) and LIGGGHTS (bench/liggghts/in.drum)
from the same numbers (imported from bench/gen_drum.py), without gravity, the drum's STL held
still unless said otherwise, 0.1 m/s normal impact speed, starting 0.01 mm apart:

    gg-head       two grains head-on
    gg-oblique    two grains, each with 0.05 m/s across the line of centres as well
    gg-stick      gg-oblique with friction 100 (the Coulomb cap never reached)
    gw-head       a grain onto the middle of a shell facet, along its normal
    gw-oblique    the same at 45 degrees
    gw-stick      gw-oblique with friction 100
    gw-turning    gw-head with the drum turning at its 30 rpm (the facet slides under the grain)
    gw-turn-stick gw-turning with friction 100

Printed per collision and code: the normal restitution (rebound over approach speed of the
normal relative velocity), the tangential velocity after (grain-grain: of the relative velocity
of the centres; grain-wall: of the centre) and the spin about y; the codes' relative difference.
The normal law and the uncapped tangential spring-dashpot are the same when the head-on and
'stick' collisions agree; the oblique ones with friction 0.5 show the Coulomb caps (LIGGGHTS caps
the spring alone and drops the dashpot while sliding; DEMFoam caps spring + dashpot, unless
--tangential-cap says otherwise).
"""
import argparse
import math
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import gen_drum as g  # noqa: E402

STEPS = 200          # 1 ms; a collision lasts t_c = 23-35 dt
V = 0.1              # normal impact speed (m/s)
GAP0 = 1.0e-5        # surface gap at the start (m)


def cases():
    r = 0.5 * g.D
    y = 0.5 * g.L
    seg = 2.0 * math.pi / g.SEGMENTS
    phi = 72.5 * seg                                        # the middle of a facet near the bottom
    n = (math.cos(phi), 0.0, math.sin(phi))                 # outwards, towards the facet
    t = (-math.sin(phi), 0.0, math.cos(phi))                # along the facet, across y
    dist = g.R * math.cos(0.5 * seg) - r - GAP0
    c = (dist * n[0], y, dist * n[2])
    s2 = 1.0 / math.sqrt(2.0)
    gg = [(-(r + 0.5 * GAP0), y, 0.0), (r + 0.5 * GAP0, y, 0.0)]
    obl = [(V * s2 * (n[i] + t[i])) for i in range(3)]
    return {
        # name: (positions, velocities, friction, normal, drum rpm)
        "gg-head": (gg, [(0.5 * V, 0.0, 0.0), (-0.5 * V, 0.0, 0.0)], g.MU, (1.0, 0.0, 0.0), 0),
        "gg-oblique": (gg, [(0.5 * V, 0.0, 0.25 * V), (-0.5 * V, 0.0, -0.25 * V)], g.MU, (1.0, 0.0, 0.0), 0),
        "gg-stick": (gg, [(0.5 * V, 0.0, 0.25 * V), (-0.5 * V, 0.0, -0.25 * V)], 100.0, (1.0, 0.0, 0.0), 0),
        "gw-head": ([c], [tuple(V * x for x in n)], g.MU, n, 0),
        "gw-oblique": ([c], [tuple(obl)], g.MU, n, 0),
        "gw-stick": ([c], [tuple(obl)], 100.0, n, 0),
        "gw-turning": ([c], [tuple(V * x for x in n)], g.MU, n, g.RPM),
        "gw-turn-stick": ([c], [tuple(V * x for x in n)], 100.0, n, g.RPM),
    }


def outcome(v0, v, w, n):
    """Normal restitution, tangential velocity (vector), spin about y."""
    n = np.asarray(n)
    if len(v) == 2:
        rel0, rel = v0[1] - v0[0], v[1] - v[0]
        spin = w[0][1]
    else:
        rel0, rel = v0[0], v[0]
        spin = w[0][1]
    e = -(rel @ n) / (rel0 @ n)
    return e, rel - (rel @ n) * n, spin


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("--demrun", default=os.path.join(HERE, "..", "build", "demCore", "demRun"))
    ap.add_argument("--liggghts", default="liggghts")
    ap.add_argument("--tangential-cap", default="")
    args = ap.parse_args()
    kinds, _ = g.coefficients()
    out = os.path.abspath(args.out)
    if os.path.isdir(out):
        shutil.rmtree(out)
    os.makedirs(out)
    stl = os.path.join(out, "drum.stl")
    g.write_stl(stl, g.stl_triangles())
    env = dict(os.environ, OMP_NUM_THREADS="1")
    print("single collisions, %d steps of %g s, no gravity, drum held still but in gw-turn* "
          "(bench/drum_pair_check.py)" % (STEPS, g.DT))
    print("  clamped-exact restitution for this damping (continuous time): grain-grain %.4f, "
          "grain-wall %.4f" % (kinds["grain-grain"]["e"], kinds["grain-wall"]["e"]))
    print("  collision      friction  e LIGGGHTS     e DEMFoam      |vt| LIGGGHTS  |vt| DEMFoam   "
          "spin_y LIGGGHTS  spin_y DEMFoam   max rel diff")
    for name, (pos, vel, mu, n, rpm) in cases().items():
        d = os.path.join(out, name)
        dd, ld = os.path.join(d, "dem"), os.path.join(d, "liggghts")
        os.makedirs(dd)
        os.makedirs(ld)
        with open(os.path.join(dd, "particles.txt"), "w") as f:
            f.write(g.dem_particles(pos, vel))
        with open(os.path.join(dd, "dem.yaml"), "w") as f:
            f.write(g.dem_case(kinds, g.dem_wall("mesh", stl="../../drum.stl", rpm=rpm), STEPS, STEPS,
                               cap=args.tangential_cap, gravity=0.0, mu=mu))
        shutil.copy(os.path.join(HERE, "liggghts", "in.drum"), os.path.join(ld, "in.drum"))
        shutil.copy(stl, os.path.join(ld, "drum.stl"))
        with open(os.path.join(ld, "pair.in"), "w") as f:
            f.write(g.lig_params(STEPS, STEPS, period=60.0 / rpm if rpm else 0.0, gravity=0.0, mu=mu))
        with open(os.path.join(ld, "data.pair"), "w") as f:
            f.write(g.lig_data(pos, vel))
        with open(os.path.join(dd, "run.log"), "w") as f:
            rc = subprocess.call([args.demrun, ".", "-threads", "1"], cwd=dd, stdout=f,
                                 stderr=subprocess.STDOUT, env=env)
        if rc != 0:
            sys.exit("demRun failed in %s (see run.log)" % dd)
        with open(os.path.join(ld, "screen.txt"), "w") as f:
            rc = subprocess.call([args.liggghts, "-in", "in.drum", "-var", "params", "pair.in",
                                  "-var", "data", "data.pair", "-log", "none", "-echo", "none",
                                  "-nocite"], cwd=ld, stdout=f, stderr=subprocess.STDOUT, env=env)
        if rc != 0 or "ERROR" in open(os.path.join(ld, "screen.txt")).read():
            sys.exit("LIGGGHTS failed in %s (see screen.txt)" % ld)
        rows = []
        for line in open(os.path.join(ld, "dump.end")).read().split("ITEM: ATOMS")[1].splitlines()[1:]:
            f = line.split()
            rows.append((int(f[0]), [float(x) for x in f[6:9]], [float(x) for x in f[9:12]]))
        rows.sort()
        lv, lw = np.array([r[1] for r in rows]), np.array([r[2] for r in rows])
        snaps = sorted(os.listdir(os.path.join(dd, "particles")))
        snaps = [s for s in snaps if s.endswith(".h5")]
        with h5py.File(os.path.join(dd, "particles", snaps[-1]), "r") as h:
            o = np.argsort(h["id"][...])
            dv, dw = h["velocity"][...][o], h["angularVelocity"][...][o]
        v0 = np.array(vel)
        el, tl, sl = outcome(v0, lv, lw, n)
        ed, td, sd = outcome(v0, dv, dw, n)
        scale = max(np.abs(lv).max(), 1e-30)
        wscale = max(np.abs(lw).max(), V / g.D)
        diff = max(np.abs(lv - dv).max() / scale, np.abs(lw - dw).max() / wscale)
        print("  %-13s  %8g  %.10f   %.10f   %.6e   %.6e   %+.6e   %+.6e   %.1e"
              % (name, mu, el, ed, np.linalg.norm(tl), np.linalg.norm(td), sl, sd, diff))
    print("  (max rel diff: largest difference of any velocity or spin component, over the largest "
          "velocity, resp. spin, of the LIGGGHTS run)")


if __name__ == "__main__":
    main()
