# expect: dem.yaml:51:
# expect: key 'neighbour.nearSkinFraction': expected a fraction of the skin from 0 (off) to 1
# defect: near list's skin larger than the skin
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
      count: 5
      seed: 1

walls:
  - name: box
    type: box
    material: steel
    min: [0, 0, 0]
    max: [0.02, 0.02, 0.04]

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

neighbour:
  skin: 0.001
  nearSkinFraction: 1.5  # <-

output:
  particles:
    interval: 0.005
  log:
    interval: 0.005

functions:
  energy:
    type: energy
    interval: 0.001
