# expect: dem.yaml:26:
# expect: key 'particles[0].fill.diameter.d63': expected a d63 and spread that put some mass between min and max
# expect: sizes in metres
# defect: d63 in mm where metres are meant (the draws between min and max never ended)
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
        distribution: rosinRammler
        d63: 4.5  # <-
        spread: 2
        min: 0.002
        max: 0.003
      count: 20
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

output:
  particles:
    interval: 0.005
  log:
    interval: 0.005

functions:
  energy:
    type: energy
    interval: 0.001
