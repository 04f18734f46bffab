# expect: dem.yaml:35:
# expect: key 'walls[0].length': expected a wall of at most
# defect: a mill 5 km long: its shell is sliced along the length (found by the fuzzer: the estimate counted the facets around only)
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
    length: 5000  # <-
    segments: 96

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
