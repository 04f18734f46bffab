# expect: dem.yaml:36:
# expect: key 'walls[0].segments': expected a wall of at most
# defect: a mill shell of a billion facets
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
  - name: mill
    type: mill
    material: steel
    diameter: 0.5
    length: 0.1
    segments: 1000000000  # <-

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
