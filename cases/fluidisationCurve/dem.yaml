# A liquid-fluidised bed: 2200 glass spheres of 2 mm (~40 mm deep, packed dry by bed/) on a
# distributor plate, water flowing up at stepped superficial velocities (0/U). The pressure
# drop follows Ergun's equation while the bed is fixed and levels off at the bed's buoyant
# weight per area once it is fluidised.
time:
  endTime: 2.4             # demFoam takes its end time from system/controlDict
  stepsPerCollision: 15

gravity: [0, 0, -9.81]

materials:
  glass: {density: 2500}
  plate: {density: 2500}

particles:
  - {material: glass, file: constant/bed.txt}

walls:
  # the column and the distributor plate at z = 20 mm (the fluid passes through it)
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
  particles: {interval: 0.4}
  restart: {interval: 2.4}
  log: {interval: 0.05}
