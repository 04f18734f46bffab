#!/usr/bin/python3
"""Regime indicators of a rotating-drum run from its HDF5 snapshots.

usage: regime.py RUN_DIR T_START
Prints the mean centre-of-mass angle of the charge (degrees from straight down, positive in the
direction the shell moves at the bottom) and the mean share of particles not touching anything
(estimated from the force: a particle in free flight feels gravity only), and the mixing
function's Lacey index of the two halves labelled at 0.25 s, with its fitted rate, and the
breakage function's JK drop-weight prediction.
"""
import glob
import math
import sys

import h5py
import numpy as np

run, t0 = sys.argv[1], float(sys.argv[2])
angles, airborne = [], []
for f in sorted(glob.glob(run + "/particles/particles_*.h5")):
    with h5py.File(f, "r") as h:
        if h.attrs["time"] < t0:
            continue
        x = h["position"][:]
        force = h["force"][:]
        r = h["radius"][:]
        m = 4.0 / 3.0 * math.pi * r**3 * 2700.0
        cx, cz = x[:, 0].mean(), x[:, 2].mean()
        # drum turns about +y: at the bottom the shell moves towards -x
        angles.append(math.degrees(math.atan2(-cx, -cz)))
        gravityOnly = np.abs(force[:, 2] + m * 9.81) < 1e-3 * m * 9.81
        gravityOnly &= np.abs(force[:, 0]) < 1e-3 * m * 9.81
        airborne.append(gravityOnly.mean())
if not angles:
    sys.exit("no snapshots after t = %g in %s" % (t0, run))
print("  charge centre-of-mass angle %6.1f deg, particles in free flight %5.1f %%"
      % (np.mean(angles), 100 * np.mean(airborne)))

# the mixing function: the two halves labelled at 0.25 s, Lacey's index since, its fitted rate
mix = np.loadtxt(run + "/postProcessing/mixing/0/mixing.dat", ndmin=2)
rate, _, m0, points = np.loadtxt(run + "/postProcessing/mixing/0/fit.dat", ndmin=2)[0]
print("  Lacey index %.2f at %.2f s, %.2f at the end (%.2f s); mixing rate %.2f 1/s (%d points)"
      % (mix[mix[:, 0] >= 0.75][0, 1], mix[mix[:, 0] >= 0.75][0, 0], mix[-1, 1], mix[-1, 0],
         rate, points))

# the breakage function: JK drop-weight t10 of every rock collision from 0.25 s on
cls = [l.split() for l in open(run + "/postProcessing/breakage/0/classes.dat") if l[0] != "#"]
impacts = sum(float(c[2]) for c in cls)
events = sum(float(c[3]) for c in cls)
rate = sum(float(c[4]) for c in cls)
progeny = sum(float(c[7]) for c in cls)
ecs = sum(float(c[3]) * float(c[5]) for c in cls) / events if events else 0.0
print("  breakage: %d impacts, %d above 1e-4 kWh/t (%.0f per second, mean Ecs %.2g kWh/t), "
      "progeny below a tenth of the size %.3g g/s" % (impacts, events, rate, ecs, 1000 * progeny))
