# expect: dem.yaml:37:
# expect: key 'walls[0].cell': expected a wall of at most
# defect: a chute cut into 10-micrometre cells
time:
  endTime: 0.01
  stepsPerCollision: 20

gravity: [0, 0, -9.81]

materials:
  glass:
    density: 2500
  steel:
    density: 7800

particles:
  - material: glass
    fill:
      region:
        type: box
        min: [0, 0, 0]
        max: [0.02, 0.02, 0.02]
      diameter:
        distribution: uniform
        min: 0.002
        max: 0.003
      count: 20
      seed: 1

walls:
  - name: chute
    type: chute
    material: steel
    length: 10
    width: 1
    angle: 30
    cell: 0.00001  # <-

interactions:
  - between: [glass, glass]
    model: linearSpringDashpot
    stiffness: 1000
    restitution: 0.6
    friction: 0.5
  - between: [glass, steel]
    model: linearSpringDashpot
    stiffness: 1000
    restitution: 0.6
    friction: 0.3

output:
  particles:
    interval: 0.005
  log:
    interval: 0.005

functions:
  energy:
    type: energy
    interval: 0.001
