# One glass sphere (2 mm) settling in a quiescent liquid column (constant/transportProperties).
# demFoam runs the fluid; the DEM here moves the sphere; trackParticles records it.
time:
  endTime: 0.6            # demFoam takes its end time from system/controlDict
  stepsPerCollision: 20

gravity: [0, 0, -9.81]

materials:
  glass: {density: 2500}
  wall: {density: 2500}

particles:
  - {material: glass, file: constant/sphere.txt}

walls:
  - {name: column, type: box, material: wall, min: [0, 0, 0], max: [0.04, 0.04, 0.3]}

interactions:
  - between: [glass, glass]
    model: linearSpringDashpot
    stiffness: 1.0e3
    restitution: 0.5
    friction: 0.3
  - between: [glass, wall]
    model: linearSpringDashpot
    stiffness: 1.0e3
    restitution: 0.5
    friction: 0.3

output:
  particles: {interval: 0.1}
  restart: {interval: 0.1}
  log: {interval: 0.1}

functions:
  sphere: {type: trackParticles, ids: [0], interval: 1.0e-3}
