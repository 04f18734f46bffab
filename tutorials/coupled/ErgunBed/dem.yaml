# A fixed bed of 2 mm glass spheres (~40 mm deep) in a water column: the bed, packed dry on its
# support plate (bed/, by Allrun), is flooded, and water is forced down through it at three
# superficial velocities (0/U). The pressure drop is compared with Ergun's equation.
time:
  endTime: 0.35            # demFoam takes its end time from system/controlDict
  stepsPerCollision: 15

gravity: [0, 0, -9.81]

materials:
  glass: {density: 2500}
  plate: {density: 2500}

particles:
  - {material: glass, file: constant/bed.txt}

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
  particles: {interval: 0.05}
  restart: {interval: 0.65}
  log: {interval: 0.05}
