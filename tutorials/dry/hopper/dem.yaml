# Hopper discharge: a conical hopper (outlet 25 mm, walls 30 degrees from the vertical) with a
# 60 mm bin on top, filled with 1500 glass beads of 4.5-5.5 mm that settle on a closed gate.
# At t = 0.4 s the gate (a plane under the outlet) drops away and the hopper drains; an outlet
# plane below records every bead that leaves. ./Allrun prints the steady discharge rate beside
# Beverloo's correlation and plots the discharged mass against time.
time:
  endTime: 2.0
  stepsPerCollision: 20

gravity: [0, 0, -9.81]

materials:
  glass: {density: 2500}
  steel: {density: 7800}

particles:
  - material: glass
    fill:
      region: {type: cylinder, base: [0, 0, 0.052], axis: [0, 0, 1], radius: 0.036, length: 0.1}
      diameter: {distribution: uniform, min: 0.0045, max: 0.0055}
      count: 1500
      seed: 4

walls:
  - name: hopper
    type: hopper
    shape: conical
    material: steel
    outlet: [0, 0, 0]
    outletDiameter: 0.025
    halfAngle: 30
    height: 0.0476
    binHeight: 0.06
    writeStl: constant/hopper.stl
  - name: gate
    type: plane
    material: steel
    point: [0, 0, 0]
    normal: [0, 0, 1]
    motion: {type: translation, velocity: [0, 0, -5], start: 0.4}

outlets:
  - name: discharge
    plane: {point: [0, 0, -0.03], normal: [0, 0, -1]}

interactions:
  - between: [glass, glass]
    model: linearSpringDashpot
    stiffness: 1.0e4
    restitution: 0.5
    friction: 0.5
  - between: [glass, steel]
    model: linearSpringDashpot
    stiffness: 1.0e4
    restitution: 0.5
    friction: 0.5

output:
  particles: {interval: 0.05}
  restart: {interval: 0.5}
  log: {interval: 0.25}

functions:
  energy: {type: energy, interval: 0.01}
  # the flow through the hopper's throat, and how long each bead of the bed takes to leave
  # once the gate opens (first in, first out, or core flow?)
  throat: {type: flowRate, interval: 0.05, plane: {point: [0, 0, 0], normal: [0, 0, -1], radius: 0.02}}
  residence:
    type: residenceTime
    interval: 0.1
    from: {region: {type: cylinder, base: [0, 0, -0.01], axis: [0, 0, 1], radius: 0.05, length: 0.2}, time: 0.4}
    to: {outlet: discharge}
    bins: 32
