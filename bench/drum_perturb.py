#!/usr/bin/python3
"""Repeated drum runs: a copy of a run_drum_compare.sh work folder with every grain of the start
moved by up to AMP m (default 1e-5) in x, y and z (seeded), the same in both codes.

    bench/drum_perturb.py SRC_WORK DST_WORK SEED [AMP]

Then run `liggghts -in in.drum` in DST_WORK/liggghts and `demRun .` in DST_WORK/dem (the start
is a lattice, and serial runs from one start are identical: the spread of repeated runs needs
starts that differ)."""
import sys, random, shutil, os
src, dst, seed = sys.argv[1], sys.argv[2], int(sys.argv[3])
amp = float(sys.argv[4]) if len(sys.argv) > 4 else 1e-5
shutil.rmtree(dst, ignore_errors=True)
os.makedirs(dst)
for d in ("dem", "liggghts"):
    shutil.copytree(os.path.join(src, d), os.path.join(dst, d), ignore=shutil.ignore_patterns("particles", "restart", "*.log", "time*.txt", "screen*", "dump*", "log.*"))
shutil.copy(os.path.join(src, "drum.stl"), dst)
rng = random.Random(seed)
n = 13080
dx = [tuple(rng.uniform(-amp, amp) for _ in range(3)) for _ in range(n)]
# DEMFoam: x y z d
p = os.path.join(dst, "dem", "particles.txt")
lines = open(p).read().splitlines()
out, k = [], 0
for l in lines:
    if l.startswith("#") or not l.strip():
        out.append(l); continue
    x, y, z, d = l.split()
    out.append("%.12e %.12e %.12e %s" % (float(x) + dx[k][0], float(y) + dx[k][1], float(z) + dx[k][2], d)); k += 1
open(p, "w").write("\n".join(out) + "\n")
assert k == n
# LIGGGHTS: id type d rho x y z
p = os.path.join(dst, "liggghts", "data.drum")
lines = open(p).read().splitlines()
out, k, atoms = [], 0, False
for l in lines:
    f = l.split()
    if atoms and len(f) == 7:
        i = int(f[0]) - 1
        for a in range(3):
            f[4 + a] = "%.12e" % (float(f[4 + a]) + dx[i][a])
        k += 1
        out.append(" ".join(f)); continue
    if l.strip() == "Atoms": atoms = True
    out.append(l)
open(p, "w").write("\n".join(out) + "\n")
assert k == n, k
print("perturbed", dst)
