# Shape heap: the same material, poured as spheres and as blocky superquadrics. A column of
# grains collapses in a slot between two walls (pseudo-2D, 6 grains deep) and spreads into a
# heap on the floor; the heapAngle function object measures the angle of repose and the packing.
# Same size (volume-equivalent diameter), density, stiffness, damping and friction in both runs,
# no rolling resistance: only the shape differs (Cleary 2009, section 3).
# ./Allrun runs both and compares them; `demRun .` runs the spheres alone.
time:
  endTime: 1.2
  stepsPerCollision: 20

gravity: [0, 0, -9.81]

materials:
  grain: {density: 2500}
  steel: {density: 7800}

particles:
  - material: grain
    fill:
      region: {type: box, min: [-0.03, 0, 0], max: [0.03, 0.024, 0.24]}
      diameter: {distribution: uniform, min: 0.0038, max: 0.0042}
      count: 600
      seed: 11
      # SHAPE (Allrun puts the blocky grains' shape block here)

walls:
  - {name: slot, type: box, material: steel, min: [-0.2, 0, 0], max: [0.2, 0.024, 0.3]}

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
  heap: {type: heapAngle, interval: 0.05, axis: x, binWidth: 0.006, depth: 0.024}
  energy: {type: energy, interval: 0.05}
