# Coarse-grained bed: 1500 glass beads (3.5-4.5 mm) poured into a 40 mm box with frictionless
# walls settle for 0.4 s; then four coarseGraining functions, Lucy kernels of 2, 4, 8 and 16 mm
# (half a bead to four beads), average density, solid fraction and stress over 0.1 s.
# ./Allrun compares their vertical profiles: how the fields depend on the kernel's width.
time:
  endTime: 0.5
  stepsPerCollision: 20

gravity: [0, 0, -9.81]

materials:
  glass: {density: 2500}
  steel: {density: 7800}

particles:
  - material: glass
    fill:
      region: {type: box, min: [0, 0, 0.0], max: [0.04, 0.04, 0.10]}
      diameter: {distribution: uniform, min: 0.0035, max: 0.0045}
      packing: 0.25
      seed: 7

walls:
  - {name: box, type: box, material: steel, min: [0, 0, 0], max: [0.04, 0.04, 0.2]}

interactions:
  - between: [glass, glass]
    model: linearSpringDashpot
    stiffness: 2.0e4
    restitution: 0.3
    friction: 0.5
  - between: [glass, steel]   # frictionless walls: the floor alone carries the weight
    model: linearSpringDashpot
    stiffness: 2.0e4
    restitution: 0.3
    friction: 0.0

output:
  particles: {interval: 0.05}
  log: {interval: 0.1}

# each grid reaches a cutoff beyond the walls and the floor, so that no contact's kernel is cut
# by the grid's edge, with points at most half a cutoff apart (2 mm for the wide kernels); a
# sample every 0.002 s from 0.4 s
functions:
  cg2: {type: coarseGraining, interval: 0.1, timeStart: 0.4, sampleInterval: 0.002, width: 0.002,
        grid: {type: box, min: [-0.002, -0.002, -0.002], max: [0.042, 0.042, 0.062], divisions: [44, 44, 64]}}
  cg4: {type: coarseGraining, interval: 0.1, timeStart: 0.4, sampleInterval: 0.002, width: 0.004,
        grid: {type: box, min: [-0.004, -0.004, -0.004], max: [0.044, 0.044, 0.064], divisions: [24, 24, 34]}}
  cg8: {type: coarseGraining, interval: 0.1, timeStart: 0.4, sampleInterval: 0.002, width: 0.008,
        grid: {type: box, min: [-0.008, -0.008, -0.008], max: [0.048, 0.048, 0.064], divisions: [28, 28, 36]}}
  cg16: {type: coarseGraining, interval: 0.1, timeStart: 0.4, sampleInterval: 0.002, width: 0.016,
         grid: {type: box, min: [-0.016, -0.016, -0.016], max: [0.056, 0.056, 0.064], divisions: [36, 36, 40]}}
  # contact force distributions of the settled bed (from 0.4 s): the exponential tail
  forces: {type: forceDistribution, interval: 0.1, timeStart: 0.4, bins: 40, maxRatio: 4}
