# Rotating drum: a thin slice of a drum (D = 0.1 m, 20 mm long, rotating end walls) partly filled
# with 4 mm grains, turning at a chosen fraction of the critical (centrifuging) speed
# omega_c = sqrt(g / (R - r)). Low fractions roll/slump, ~0.3 cascades, ~0.8 cataracts.
# ./Allrun runs three speeds and reports the regime indicators.
time:
  endTime: 1.5
  stepsPerCollision: 20

gravity: [0, 0, -9.81]

materials:
  rock:  {density: 2700}
  liner: {density: 7800}

particles:
  - material: rock
    fill:
      region: {type: cylinder, base: [0, 0.001, 0], axis: [0, 1, 0], radius: 0.047, length: 0.018}
      diameter: {distribution: uniform, min: 0.0036, max: 0.0044}
      packing: 0.22
      seed: 3

walls:
  - name: drum
    type: cylinder
    material: liner
    base: [0, 0, 0]
    axis: [0, 1, 0]
    radius: 0.05
    length: 0.02
    capped: true
    motion: {type: rotation, criticalSpeedFraction: 0.3}

interactions:
  - between: [rock, rock]
    model: linearSpringDashpot
    stiffness: 2.0e4
    restitution: 0.5
    friction: 0.6
  - between: [rock, liner]
    model: linearSpringDashpot
    stiffness: 2.0e4
    restitution: 0.5
    friction: 0.8
    rollingFriction: 0.05

output:
  particles: {interval: 0.05}
  restart: {interval: 0.5}
  log: {interval: 0.25}

functions:
  energy: {type: energy, interval: 0.01}
  # the two-halves test: the grains right of the axis at 0.25 s (settled) are the tracer;
  # Lacey's index over rings x sectors of the drum's cross-section shows them mixing
  mixing:
    type: mixing
    interval: 0.05
    property: label
    label: {point: [0, 0, 0], normal: [1, 0, 0]}
    labelTime: 0.25
    cells: {type: cylinder, origin: [0, 0, 0], axis: [0, 1, 0], radius: 0.05, length: 0.02, divisions: [3, 16, 1]}
    minParticles: 10
  # breakage predicted by the JK drop-weight model (a medium ore: A = 60 %, b = 1.5 t/kWh) for
  # every collision from 0.25 s on; size classes of 0.2 mm across the feed
  breakage:
    type: breakage
    interval: 0.25
    timeStart: 0.25
    materials: [rock]
    A: 60
    b: 1.5
    minEnergy: 1.0e-4
    sizeClasses: [0.0038, 0.004, 0.0042]
