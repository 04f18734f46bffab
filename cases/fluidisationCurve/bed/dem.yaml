# The dry packing of the Ergun bed: 2200 glass spheres of 2 mm poured onto the support plate
# (demRun bed/); Allrun turns its last snapshot into ../constant/bed.txt.
time:
  endTime: 0.5
  stepsPerCollision: 15

gravity: [0, 0, -9.81]

materials:
  glass: {density: 2500}
  plate: {density: 2500}

particles:
  - material: glass
    fill:
      region: {type: box, min: [0, 0, 0.021], max: [0.02, 0.02, 0.12]}
      diameter: {distribution: fixed, value: 0.002}
      count: 2200
      seed: 3

walls:
  # the column and the support plate at z = 20 mm (the fluid passes through it)
  - {name: column, type: box, material: plate, min: [0, 0, 0.02], max: [0.02, 0.02, 0.15]}

interactions:
  - between: [glass, glass]
    model: linearSpringDashpot
    stiffness: 300
    restitution: 0.1
    friction: 0.4
  - between: [glass, plate]
    model: linearSpringDashpot
    stiffness: 300
    restitution: 0.1
    friction: 0.4

output:
  particles: {interval: 0.5}
  restart: {interval: 0.5}
  log: {interval: 0.1}
