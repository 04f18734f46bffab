#!/usr/bin/python3
"""A slice of a mill with a million spheres, for the speed of demRun at industrial size (issue 21).

    bench/gen_mill_slice.py --out DIR [--count 1000000] [--steps 300]

A mill of 0.6 m inside diameter and 0.04 m of its length (end walls included), eight lifter bars
20 mm high, turning at 75 % of the critical speed; `count` glass spheres of 1.5 mm start on a
simple-cubic lattice filling the lowest part of the space inside the lifters' tips: columns at
rest on each other, each gap between layers closed by the weight of the layers above it (the
overlap kn delta = n m g), so that the bed is loaded from the first step, as a settled charge
is, without the minutes of settling; side by side they press by about one grain's weight. The
bed starts just clear of the lifters, falls onto them and is turned. Linear spring-dashpot,
kn 1e4 N/m, restitution 0.5, friction 0.5, dt 2e-6 s (about t_c / 22), skin 0.3 mm. Writes
DIR/dem.yaml and DIR/particles.txt; bench/run_mill_slice.sh runs it."""
import argparse
import math
import os

D, L = 0.6, 0.04           # mill inside diameter and slice length (m)
LIFTER_H, LIFTER_W = 0.02, 0.02
d = 0.0015                 # sphere diameter (m)
SPACING = d - 4e-9  # across: pressed by about a grain's weight (m g / kn = 4.3e-9 m)
KN = 1.0e4
DT = 2e-6


def layers(count):
    """The lowest `count` sites of a simple-cubic lattice inside the lifters' tips and the end
    walls, as a list of layers (z ascending) of (x, y) sites, each layer filled in x then y."""
    r = 0.5 * d
    inner = 0.5 * D - LIFTER_H - r - 0.0005  # clear of the lifter tips
    ny = int(math.floor((L - d) / SPACING)) + 1
    y0 = 0.5 * (L - (ny - 1) * SPACING) - 0.5 * L  # centred on the mill's mid-plane (y = 0)
    out, n, z = [], 0, -inner
    while n < count:
        half = math.sqrt(max(0.0, inner * inner - z * z))
        nx = int(math.floor(2 * half / SPACING)) + 1 if half > 0 else 0
        x0 = -0.5 * (nx - 1) * SPACING
        layer = [(x0 + i * SPACING, y0 + j * SPACING) for i in range(nx) for j in range(ny)]
        layer = layer[:count - n]
        out.append(layer)
        n += len(layer)
        z += d
        if z > inner:
            raise SystemExit("the mill holds only %d lattice sites" % n)
    return out, -inner


def lattice(count, m):
    """The sites with the layers pressed together by the weight above each gap."""
    lay, z = layers(count)
    weight = m * 9.81
    sites = []
    for k, layer in enumerate(lay):
        sites += [(x, y, z) for x, y in layer]
        above = len(lay) - 1 - k  # layers resting on this gap
        z += d - above * weight / KN
    return sites


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("--count", type=int, default=1000000)
    ap.add_argument("--steps", type=int, default=300)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    m = 2500.0 * math.pi / 6.0 * d ** 3
    sites = lattice(a.count, m)
    with open(os.path.join(a.out, "particles.txt"), "w") as f:
        f.write("# x y z diameter (m), written by bench/gen_mill_slice.py\n")
        for x, y, z in sites:
            f.write("%.10e %.10e %.10e %.4e\n" % (x, y, z, d))
    with open(os.path.join(a.out, "dem.yaml"), "w") as f:
        f.write("""# A slice of a mill with %d spheres (bench/gen_mill_slice.py): speed at industrial size.
time: {endTime: %.10g, timeStep: %g}
gravity: [0, 0, -9.81]
materials:
  glass: {density: 2500}
  liner: {density: 7800}
particles:
  - {material: glass, file: particles.txt}
walls:
  - name: mill
    type: mill
    material: liner
    diameter: %g
    length: %g
    centre: [0, 0, 0]
    axis: [0, 1, 0]
    lifters: {count: 8, height: %g, topWidth: %g, faceAngle: 15}
    motion: {type: rotation, criticalSpeedFraction: 0.75}
interactions:
  - {between: [glass, glass], model: linearSpringDashpot, stiffness: 1.0e4, restitution: 0.5, friction: 0.5}
  - {between: [glass, liner], model: linearSpringDashpot, stiffness: 1.0e4, restitution: 0.5, friction: 0.5}
neighbour: {skin: 0.0003}
integration: {sphereOrientation: false}
output:
  particles: {interval: 100}   # none during the run (the end state only)
  restart: {interval: 0}
  log: {interval: %.10g}   # every 100 steps, with the steps/s of each stretch
""" % (len(sites), a.steps * DT, DT, D, L, LIFTER_H, LIFTER_W, 100 * DT * (1 - 1e-9)))
    print("%d spheres of %g m, lattice top at z = %.4f m; particle mass %.4g kg" %
          (len(sites), d, sites[-1][2], m))


if __name__ == "__main__":
    main()
