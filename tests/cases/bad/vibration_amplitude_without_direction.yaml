# expect: key 'walls[0].motion.amplitude': expected [ax, ay, az] in m (or one number with a 'direction')
# defect: one vibration amplitude without the direction it acts along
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
  - name: deck
    type: plane
    material: steel
    point: [0, 0, 0]
    normal: [0, 0, 1]
    motion: {type: vibration, frequency: 15, amplitude: 0.003}  # <-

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
