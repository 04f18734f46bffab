# Shape heap: the same material, poured as spheres and as two kinds of superquadric. 300 grains
# rain from a column into a slot between two walls (pseudo-2D, 3 grains deep) and spread into a
# heap on the floor; the heapAngle function object measures the angle of repose and the packing.
# Same size (volume-equivalent diameter 4 mm), density, stiffness, damping and friction in every
# run, no rolling resistance: only the shape differs (Cleary 2009, section 3).
# ./Allrun runs spheres, blocks and rods and compares them; `demRun .` runs the spheres alone.
time:
  endTime: 0.8
  stepsPerCollision: 20

gravity: [0, 0, -9.81]

materials:
  grain: {density: 2500}
  steel: {density: 7800}

particles:
  - material: grain
    fill:
      region: {type: box, min: [-0.02, 0, 0], max: [0.02, 0.012, 0.38]}
      diameter: {distribution: uniform, min: 0.0038, max: 0.0042}
      count: 300
      seed: 11
      # SHAPE (Allrun puts the superquadrics' shape block here)

walls:
  - {name: slot, type: box, material: steel, min: [-0.2, 0, 0], max: [0.2, 0.012, 0.4]}

interactions:
  - between: [grain, grain]
    model: linearSpringDashpot
    stiffness: 2.0e4
    restitution: 0.3
    friction: 0.5
  - between: [grain, steel]
    model: linearSpringDashpot
    stiffness: 2.0e4
    restitution: 0.3
    friction: 0.5

output:
  particles: {interval: 0.1}
  restart: {interval: 0.5}
  log: {interval: 0.1}

functions:
  heap: {type: heapAngle, interval: 0.05, axis: x, binWidth: 0.006, depth: 0.012}
  energy: {type: energy, interval: 0.05}
