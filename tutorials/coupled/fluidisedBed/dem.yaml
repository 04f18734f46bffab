# A pseudo-2D bubbling fluidised bed: the ~24,750 glass grains of 2.5 mm of OpenFOAM's DPMFoam
# tutorial "Goldschmidt" (their start positions, converted by Allrun into constant/grains.txt),
# fluidised by air at 1.875 m/s.
time:
  endTime: 1.5                # demFoam takes its end time from system/controlDict
  stepsPerCollision: 15

gravity: [0, 0, -9.81]

materials:
  glass: {density: 2526, youngsModulus: 1.0e8, poissonRatio: 0.35}
  wall:  {density: 2526, youngsModulus: 1.0e8, poissonRatio: 0.23}

particles:
  - {material: glass, file: constant/grains.txt}

walls:
  - {name: column, type: box, material: wall, min: [-0.0075, -0.075, 0], max: [0.0075, 0.075, 0.45]}

interactions:
  - between: [glass, glass]
    model: hertzMindlin
    restitution: 0.9
    friction: 0.1
  - between: [glass, wall]
    model: hertzMindlin
    restitution: 0.9
    friction: 0.09

output:
  particles: {interval: 0.05}   # 6 MB a snapshot
  restart: {interval: 0.5}
  log: {interval: 0.01}
