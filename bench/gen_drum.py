#!/usr/bin/env python3
"""Write the rotating-drum DEMFoam-vs-LIGGGHTS problem, identically for both codes.

    bench/gen_drum.py --out DIR [--steps 80000] [--sample 10000] [--warmup STEPS/2]
                      [--check-steps 2000] [--check-every 100] [--wall mesh|cylinder]
                      [--tangential-cap VALUE]

This script is the single source of every number of the problem (issue 21). It writes

    DIR/drum.stl              the drum: 96-segment shell (2 x 96 triangles) and two end caps
                              (fans of 96 triangles from the cap centres), normals into the drum
    DIR/dem/dem.yaml          DEMFoam, the timed run (from bench/dem/drum.yaml.in)
    DIR/dem/particles.txt     the initial particles (x y z diameter)
    DIR/check/dem.yaml        DEMFoam, the short equal-physics check (snapshots every check-every)
    DIR/liggghts/in.drum      LIGGGHTS script (copied from bench/liggghts/in.drum)
    DIR/liggghts/params.in    LIGGGHTS variables and per-type-pair coefficients, timed run
    DIR/liggghts/check.in     the same for the check run (other step counts, thermo interval)
    DIR/liggghts/data.drum    the same initial particles as a LIGGGHTS data file
    DIR/problem.txt           human-readable summary (geometry, coefficients and their
                              conversion to DEMFoam's keys, t_c, sampling)

The problem
  Drum of radius R = 0.1 m and length L = 0.05 m, axis along +y from y = 0 to y = L through
  x = z = 0, closed by two end caps, turning at +30 rpm about +y (right-handed: the wall at
  x = -R moves up, so the charge is lifted on the -x side). 13,080 glass spheres of 3 mm,
  density 2500, at rest on a simple-cubic lattice of spacing 3.05 mm (the lattice points whose
  spheres keep a gap of GAP from the shell's flat facets and from the caps, lowest first), each
  moved by up to JITTER = 1e-5 m along x, y and z (seeded; --jitter). Without it the 16 planes
  of the lattice along y never touch each other (3.05 mm apart) and no force has a y component,
  so a code that keeps that symmetry exactly (DEMFoam does) runs 16 two-dimensional layers while
  one whose round-off breaks it (LIGGGHTS) runs a three-dimensional charge: the two then reach
  different steady states (20 against 32 degrees) from the same equations.
  Gravity -9.81 m/s^2 along z. dt = 5e-6 s, neighbour skin 0.6 mm.

Contact law (both codes, grain-grain and grain-wall): linear spring-dashpot,
  Fn = max(0, kn delta - Cn vn), tangential incremental spring kt with dashpot Ct, Coulomb
  cap mu Fn, with kn = kt = 1e4 N/m, Cn = Ct = 0.1812 N s/m (absolute), mu = 0.5, no rolling
  friction. LIGGGHTS takes exactly these numbers (hooke/stiffness, absolute_damping on,
  limitForce on). DEMFoam's linearSpringDashpot takes the damping as a restitution e and a
  tangentialDampingRatio r instead, and computes per contact
      Cn = 2 zeta sqrt(kn m*),  Ct = 2 (r zeta) sqrt(kt 2/7 m*),
  with zeta from e by the clamped-exact relation (demCore/src/contact/Restitution.cpp). So for
  each pair kind (grain-grain m* = m/2, grain-wall m* = m) this script computes zeta = Cn /
  (2 sqrt(kn m*)), the restitution e that the clamped-exact relation gives for that zeta (what
  DEMFoam inverts back to zeta), and r = (Ct / (2 sqrt(kt 2/7 m*))) / zeta. It inverts e again
  as DEMFoam does (bisection) and prints the Cn and Ct that come back.
"""
import argparse
import json
import math
import random
import os
import re
import shutil
import sys

HERE = os.path.dirname(os.path.abspath(__file__))

# ---- the problem (issue 21) ---------------------------------------------------------------
R = 0.1              # drum radius (m): the STL's vertices lie on it
L = 0.05             # drum length (m), y from 0 to L
SEGMENTS = 96        # facets around the shell, and triangles of each cap's fan
RPM = 30.0           # about +y, right-handed (LIGGGHTS: period 60/RPM = 2 s)
N = 13080            # spheres
D = 3.0e-3           # diameter (m)
RHO = 2500.0         # density (kg/m^3)
SPACING = 3.05e-3    # simple-cubic lattice spacing (m)
JITTER = 1e-5        # each site moved by up to this along each axis (m): breaks the symmetry
GAP = SPACING - D    # gap of the lattice spheres to the walls (m): as between neighbours
GRAVITY = -9.81      # along z (m/s^2)
KN = 1.0e4           # normal stiffness (N/m), all pairs
KT = 1.0e4           # tangential stiffness (N/m), all pairs
CN = 0.1812          # normal dashpot (N s/m), all pairs (LIGGGHTS gamman_abs)
CT = 0.1812          # tangential dashpot (N s/m), all pairs (LIGGGHTS gammat_abs)
MU = 0.5             # sliding friction, grain-grain and grain-wall
DT = 5.0e-6          # time step (s)
SKIN = 0.6e-3        # neighbour skin (m)
DOMAIN_MARGIN = 5.0e-3   # LIGGGHTS domain beyond the drum (m)


def clamped_restitution(zeta):
    """Restitution of the clamped linear spring-dashpot for damping ratio zeta < 1: the same
    expression as dem::clampedLinearCollision (Schwager & Poeschel 2007)."""
    w = math.sqrt(1.0 - zeta * zeta)
    phase = math.pi - math.atan2(2.0 * zeta * w, w * w - zeta * zeta)
    t = phase / w
    return -math.exp(-zeta * t) * (math.cos(phase) - zeta / w * math.sin(phase)), t


def damping_ratio_clamped(e):
    """zeta from e by bisection on [0, 1000], as dem::linearDampingRatio (zeta < 1 branch)."""
    lo, hi = 0.0, 1e3
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        r = clamped_restitution(mid)[0] if mid < 1.0 - 1e-9 else 0.0
        if r > e:
            lo = mid
        else:
            hi = mid
        if hi - lo < 1e-13 * (1.0 + hi):
            break
    return 0.5 * (lo + hi)


def sphere_mass(d, rho):
    return rho * math.pi / 6.0 * d ** 3


def lattice(jitter=JITTER):
    """The N lowest sites of the simple-cubic lattice inside the drum. Sites: x = i a, z = zmin +
    k a (zmin = the lowest allowed centre below the axis), y centred on L/2. A site is kept when
    its sphere is at least GAP from the caps and from the flat facets of the 96-gon (whose
    distance from the axis is R cos(pi/96)). Order: lowest layer first; within a layer from the
    middle outwards (|x|, then x, then y), so the top layer is filled symmetrically."""
    a, r = SPACING, 0.5 * D
    rho_max = R * math.cos(math.pi / SEGMENTS) - r - GAP
    ny = int(math.floor((L - 2.0 * (r + GAP)) / a)) + 1
    ys = [0.5 * L + (j - 0.5 * (ny - 1)) * a for j in range(ny)]
    if ys[0] < r + GAP - 1e-15:
        sys.exit("lattice does not fit between the caps")
    zmin = -rho_max
    sites = []
    k = 0
    while len(sites) < N:
        z = zmin + k * a
        if z > rho_max:
            sys.exit("the drum holds only %d lattice sites, wanted %d" % (len(sites), N))
        imax = int(math.floor(math.sqrt(max(rho_max ** 2 - z * z, 0.0)) / a + 1e-12))
        layer = []
        for i in range(-imax, imax + 1):
            x = i * a
            if x * x + z * z > rho_max ** 2:
                continue
            for y in ys:
                layer.append((abs(i), i, y, (x, y, z)))
        layer.sort()
        sites.extend(p for (_, _, _, p) in layer)
        k += 1
    sites = sites[:N]
    if jitter > 0.0:
        rng = random.Random(21)
        sites = [tuple(c + rng.uniform(-jitter, jitter) for c in p) for p in sites]
    return sites, ys, rho_max


def stl_triangles():
    """Shell and caps, each triangle with its normal pointing into the drum."""
    c = [math.cos(2.0 * math.pi * k / SEGMENTS) for k in range(SEGMENTS)]
    s = [math.sin(2.0 * math.pi * k / SEGMENTS) for k in range(SEGMENTS)]
    # exactly 0 and +-1 where they should be, so that the printed vertices are symmetric
    c = [0.0 if abs(v) < 1e-15 else v for v in c]
    s = [0.0 if abs(v) < 1e-15 else v for v in s]

    def ring(k, y):
        k %= SEGMENTS
        return (R * c[k], y, R * s[k])

    tris = []
    for k in range(SEGMENTS):
        a0, a1, b0, b1 = ring(k, 0.0), ring(k + 1, 0.0), ring(k, L), ring(k + 1, L)
        mid = 0.5 * (math.pi * (2 * k + 1) / SEGMENTS)
        inward = (-math.cos(2 * mid), 0.0, -math.sin(2 * mid))
        tris.append(((a0, a1, b1), inward))
        tris.append(((a0, b1, b0), inward))
    for k in range(SEGMENTS):
        tris.append((((0.0, 0.0, 0.0), ring(k, 0.0), ring(k + 1, 0.0)), (0.0, 1.0, 0.0)))
    for k in range(SEGMENTS):
        tris.append((((0.0, L, 0.0), ring(k, L), ring(k + 1, L)), (0.0, -1.0, 0.0)))
    out = []
    for (p, q, w), want in tris:
        u = [q[i] - p[i] for i in range(3)]
        v = [w[i] - p[i] for i in range(3)]
        n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
        if sum(n[i] * want[i] for i in range(3)) < 0.0:       # wind it the other way
            q, w = w, q
            n = tuple(-x for x in n)
        m = math.sqrt(sum(x * x for x in n))
        out.append((tuple(x / m for x in n), (p, q, w)))
    return out


def write_stl(path, tris):
    with open(path, "w") as f:
        f.write("solid drum\n")
        for n, vs in tris:
            f.write("  facet normal %.10e %.10e %.10e\n    outer loop\n" % n)
            for v in vs:
                f.write("      vertex %.10e %.10e %.10e\n" % v)
            f.write("    endloop\n  endfacet\n")
        f.write("endsolid drum\n")


def fmt(x):
    return repr(float(x))


def coefficients():
    """Per pair kind: m*, zeta, the restitution e and tangentialDampingRatio for DEMFoam, and
    the Cn, Ct that DEMFoam gets back from them; and the shortest collision time."""
    m = sphere_mass(D, RHO)
    kinds = {}
    for name, meff in (("grain-grain", 0.5 * m), ("grain-wall", m)):
        zeta = CN / (2.0 * math.sqrt(KN * meff))
        if not zeta < 1.0 - 1e-9:
            sys.exit("%s: zeta %g >= 1 is not handled here" % (name, zeta))
        e, w0tc = clamped_restitution(zeta)
        zeta_t = CT / (2.0 * math.sqrt(KT * 2.0 / 7.0 * meff))
        ratio = zeta_t / zeta
        # what DEMFoam does with e and ratio
        zeta_back = damping_ratio_clamped(e)
        cn_back = 2.0 * zeta_back * math.sqrt(KN * meff)
        ct_back = 2.0 * ratio * zeta_back * math.sqrt(KT * 2.0 / 7.0 * meff)
        kinds[name] = dict(meff=meff, zeta=zeta, e=e, ratio=ratio, zeta_t=zeta_t,
                           cn_back=cn_back, ct_back=ct_back, tc=w0tc / math.sqrt(KN / meff),
                           e_textbook=math.exp(-zeta * math.pi / math.sqrt(1 - zeta * zeta)))
    tc_min = min(k["tc"] for k in kinds.values())
    if DT > tc_min / 5.0:
        sys.exit("dt = %g exceeds t_c/5 = %g (DEMFoam refuses it)" % (DT, tc_min / 5.0))
    return kinds, tc_min


def dem_wall(kind, stl="../drum.stl", rpm=RPM):
    """The walls: entry of DEMFoam's case (rpm 0: a static drum)."""
    motion = ("    motion: {type: rotation, origin: [0, 0, 0], axis: [0, 1, 0], rpm: %s}\n" % fmt(rpm)
              if rpm else "")
    if kind == "mesh":
        return ("  # the STL that LIGGGHTS reads, turning about +y through the origin\n"
                "  - name: drum\n    type: mesh\n    material: steel\n    file: %s\n" % stl + motion)
    return ("  # WALL=cylinder: the analytic capped cylinder instead of the STL (the STL's flat\n"
            "  # facets lie up to R (1 - cos(pi/96)) = %.3g mm inside this radius)\n"
            "  - name: drum\n    type: cylinder\n    material: steel\n    base: [0, 0, 0]\n"
            "    axis: [0, 1, 0]\n    radius: %s\n    length: %s\n    capped: true\n"
            % (1e3 * R * (1 - math.cos(math.pi / SEGMENTS)), fmt(R), fmt(L))
            + (motion.replace("origin: [0, 0, 0], axis: [0, 1, 0], ", "") if rpm else ""))


def dem_case(kinds, wall, steps, every, cap="", gravity=GRAVITY, mu=MU, kind="mesh"):
    """DEMFoam's dem.yaml from bench/dem/drum.yaml.in: a run of `steps` steps with snapshots and
    log lines every `every` steps."""
    with open(os.path.join(HERE, "dem", "drum.yaml.in")) as f:
        txt = f.read()
    cap_line = ("    tangentialCap: %s\n" % cap) if cap else ""
    txt = txt.replace("@TANGENTIAL_CAP@\n", cap_line)     # a whole line, or nothing
    subs = {
        "DT": fmt(DT), "DENSITY": fmt(RHO), "GRAVITY": fmt(gravity), "WALL": wall.rstrip("\n"),
        "KN": fmt(KN), "KT_RATIO": fmt(KT / KN), "MU": fmt(mu), "SKIN": fmt(SKIN),
        "E_GG": fmt(kinds["grain-grain"]["e"]), "E_GW": fmt(kinds["grain-wall"]["e"]),
        "TR_GG": fmt(kinds["grain-grain"]["ratio"]), "TR_GW": fmt(kinds["grain-wall"]["ratio"]),
        "N": str(N), "WALL_KIND": kind, "END_TIME": fmt(steps * DT),
        # DEMFoam writes when its clock (a sum of time steps) reaches a multiple of the interval;
        # a hair under every*dt, so that the rounding of that sum cannot put it one step late
        "SNAP_INTERVAL": fmt(every * DT * (1.0 - 1e-9)), "LOG_INTERVAL": fmt(every * DT * (1.0 - 1e-9)),
    }
    for k, v in subs.items():
        txt = txt.replace("@%s@" % k, v)
    left = re.findall(r"@[A-Z0-9_]+@", txt)
    if left:
        sys.exit("unfilled placeholders in drum.yaml.in: %s" % left)
    return txt


def lig_params(steps, every, period=60.0 / RPM, gravity=GRAVITY, mu=MU):
    """LIGGGHTS' params file for in.drum (period 0: a static drum; gravity 0: none)."""
    t = "# written by bench/gen_drum.py\n"
    t += "variable dt equal %s\n" % fmt(DT)
    t += "variable skin equal %s\n" % fmt(SKIN)
    t += "variable nsteps equal %d\n" % steps
    t += "variable nthermo equal %d\n" % every
    t += "variable period equal %s\n" % fmt(period)
    t += "variable gravity equal %s\n" % fmt(-gravity)
    # type 1 = grains, type 2 = the drum; every pair the same numbers
    for key, val in (("kn", KN), ("kt", KT), ("gamman_abs", CN), ("gammat_abs", CT),
                     ("coefficientFriction", mu)):
        t += "fix m_%s all property/global %s peratomtypepair 2 %s\n" % (key, key, " ".join([fmt(val)] * 4))
    return t


def lig_data(parts, vel=None):
    """LIGGGHTS data file: type-1 grains at parts (x, y, z), optionally with velocities."""
    t = "LIGGGHTS data file, written by bench/gen_drum.py\n\n"
    t += "%d atoms\n2 atom types\n\n" % len(parts)
    t += "%.10e %.10e xlo xhi\n" % (-R - DOMAIN_MARGIN, R + DOMAIN_MARGIN)
    t += "%.10e %.10e ylo yhi\n" % (-DOMAIN_MARGIN, L + DOMAIN_MARGIN)
    t += "%.10e %.10e zlo zhi\n\n" % (-R - DOMAIN_MARGIN, R + DOMAIN_MARGIN)
    t += "Atoms\n\n"
    # atom_style granular: id type diameter density x y z
    t += "".join("%d 1 %.10e %s %.10e %.10e %.10e\n" % (k + 1, D, fmt(RHO), x, y, z)
                 for k, (x, y, z) in enumerate(parts))
    if vel is not None:
        t += "\nVelocities\n\n"
        t += "".join("%d %.10e %.10e %.10e 0 0 0\n" % (k + 1, u, v, w) for k, (u, v, w) in enumerate(vel))
    return t


def dem_particles(parts, vel=None):
    t = "# x y z diameter (m)%s, written by bench/gen_drum.py\n" % (" vx vy vz (m/s)" if vel else "")
    for k, (x, y, z) in enumerate(parts):
        t += "%.10e %.10e %.10e %.10e" % (x, y, z, D)
        t += (" %.10e %.10e %.10e\n" % vel[k]) if vel else "\n"
    return t


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("--steps", type=int, default=80000)
    ap.add_argument("--sample", type=int, default=10000)
    ap.add_argument("--warmup", type=int, default=None, help="default: steps/2")
    ap.add_argument("--check-steps", type=int, default=2000)
    ap.add_argument("--check-every", type=int, default=100)
    ap.add_argument("--wall", choices=["mesh", "cylinder"], default="mesh")
    ap.add_argument("--jitter", type=float, default=JITTER,
                    help="largest move of a lattice site along each axis (m); 0: the bare lattice")
    ap.add_argument("--tangential-cap", default="",
                    help="DEMFoam linearSpringDashpot 'tangentialCap' (left out when empty)")
    args = ap.parse_args()
    warmup = args.steps // 2 if args.warmup is None else args.warmup
    if args.steps < 1 or args.sample < 1 or not 0 <= warmup <= args.steps:
        sys.exit("need steps >= 1, sample >= 1, 0 <= warmup <= steps")
    if args.check_steps < 0 or args.check_every < 1:
        sys.exit("need check-steps >= 0, check-every >= 1")
    if args.tangential_cap and not re.match(r"^[A-Za-z0-9_.+-]+$", args.tangential_cap):
        sys.exit("tangential-cap must be a plain word or number (got %r)" % args.tangential_cap)

    kinds, tc_min = coefficients()
    m = sphere_mass(D, RHO)
    # the tangential ratio is the same for both kinds (Ct/Cn and kt/kn are); DEMFoam takes it
    # per interaction, so each gets its own anyway
    omega = 2.0 * math.pi * RPM / 60.0
    period = 60.0 / RPM

    parts, ys, rho_max = lattice(args.jitter)
    tris = stl_triangles()

    out = os.path.abspath(args.out)
    dem_dir, chk_dir, lig_dir = (os.path.join(out, s) for s in ("dem", "check", "liggghts"))
    for dd in (dem_dir, chk_dir, lig_dir):
        if os.path.isdir(dd):
            shutil.rmtree(dd)
        os.makedirs(dd)
    stl = os.path.join(out, "drum.stl")
    write_stl(stl, tris)

    # ---- DEMFoam -----------------------------------------------------------------------
    for d in (dem_dir, chk_dir):
        with open(os.path.join(d, "particles.txt"), "w") as f:
            f.write(dem_particles(parts))
    wall = dem_wall(args.wall)
    for d, steps, every in ((dem_dir, args.steps, args.sample),
                            (chk_dir, args.check_steps, args.check_every)):
        if steps > 0:
            with open(os.path.join(d, "dem.yaml"), "w") as f:
                f.write(dem_case(kinds, wall, steps, every, cap=args.tangential_cap, kind=args.wall))

    # ---- LIGGGHTS ----------------------------------------------------------------------
    shutil.copy(os.path.join(HERE, "liggghts", "in.drum"), os.path.join(lig_dir, "in.drum"))
    shutil.copy(stl, os.path.join(lig_dir, "drum.stl"))
    for name, steps, every in (("params.in", args.steps, args.sample),
                               ("check.in", args.check_steps, args.check_every)):
        with open(os.path.join(lig_dir, name), "w") as f:
            f.write(lig_params(steps, every))
    with open(os.path.join(lig_dir, "data.drum"), "w") as f:
        f.write(lig_data(parts))

    # ---- summary -----------------------------------------------------------------------
    zs = sorted(set(p[2] for p in lattice(0.0)[0]))  # the layers of the bare lattice
    solid = N * math.pi / 6 * D ** 3
    lines = [
        "rotating drum (issue 21), DEMFoam wall: %s%s" % (args.wall,
            ", tangentialCap: " + args.tangential_cap if args.tangential_cap else ""),
        "drum R %g m, L %g m, axis +y through the origin (y 0..L), %d-segment STL: %d triangles "
        "(shell 2 x %d, caps 2 x %d), normals into the drum" % (R, L, SEGMENTS, len(tris),
                                                              SEGMENTS, SEGMENTS),
        "rotation %+g rpm about +y (omega %.6g rad/s, LIGGGHTS period %g s), right-handed: the "
        "wall at x = -R moves up" % (RPM, omega, period),
        "grains %d x %g m, density %g, mass %.6g kg, solid volume %.6g m^3 = %.2f %% of the drum"
        % (N, D, RHO, m, solid, 100 * solid / (math.pi * R * R * L)),
        "start at rest: simple-cubic lattice, each site moved by up to " + repr(args.jitter) + " m, spacing %g m, %d sites along y (%.6g..%.6g), %d layers "
        "from z = %.6g to %.6g m; sphere-wall gap >= %g m (to the facets, at R cos(pi/%d) = %.6g)"
        % (SPACING, len(ys), ys[0], ys[-1], len(zs), zs[0], zs[-1], GAP, SEGMENTS,
           R * math.cos(math.pi / SEGMENTS)),
        "gravity %g m/s^2 along z; dt %g s; skin %g m" % (GRAVITY, DT, SKIN),
        "timed run %d steps (%g s = %.3g turns), samples every %d steps from step %d on; "
        "check run %d steps, KE every %d" % (args.steps, args.steps * DT,
                                             args.steps * DT / period, args.sample, warmup,
                                             args.check_steps, args.check_every),
        "contact: kn %g N/m, kt %g N/m, Cn = gamman_abs %g N s/m, Ct = gammat_abs %g N s/m, "
        "friction %g, no rolling friction (all pairs)" % (KN, KT, CN, CT, MU),
        "DEMFoam linearSpringDashpot: stiffness %s, tangentialStiffnessRatio %s, restitution and "
        "tangentialDampingRatio per pair kind:" % (fmt(KN), fmt(KT / KN)),
        "  kind         m*(kg)        zeta      e (clamped-exact)    tangentialDampingRatio  "
        "zeta_t    e textbook  t_c/dt   Cn, Ct back from e (N s/m)",
    ]
    for name, k in kinds.items():
        lines.append("  %-11s  %.6e  %.6f  %-19s  %-22s  %.6f  %.4f      %.2f    %.10g, %.10g"
                     % (name, k["meff"], k["zeta"], fmt(k["e"]), fmt(k["ratio"]), k["zeta_t"],
                        k["e_textbook"], k["tc"] / DT, k["cn_back"], k["ct_back"]))
    lines.append("  (e textbook = exp(-pi zeta / sqrt(1 - zeta^2)), the restitution of the unclamped "
                 "law with this zeta; both codes clamp, so the actual one is the clamped-exact e)")
    lines.append("t_c min %.6g s = %.2f dt" % (tc_min, tc_min / DT))
    with open(os.path.join(out, "problem.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")
    # what bench/drum_analysis.py needs, so that it holds no number of its own
    with open(os.path.join(out, "problem.json"), "w") as f:
        json.dump(dict(R=R, L=L, segments=SEGMENTS, rpm=RPM, omega=omega, n=N, d=D, rho=RHO,
                       dt=DT, kn=KN, kt=KT, cn=CN, ct=CT, mu=MU, wall=args.wall,
                       tangential_cap=args.tangential_cap, steps=args.steps, sample=args.sample,
                       warmup=warmup, check_steps=args.check_steps, check_every=args.check_every,
                       meff={k: v["meff"] for k, v in kinds.items()},
                       restitution={k: v["e"] for k, v in kinds.items()},
                       tangential_damping_ratio={k: v["ratio"] for k, v in kinds.items()}),
                  f, indent=1)
    sys.stdout.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
