# The simulation fuzzed restart files are read into: a few grains on a mesh floor in a box,
# touching each other and the walls, so that a seed restart holds pair and wall contacts.
time:
  endTime: 0.02
  timeStep: 2e-5
gravity: [0, 0, -9.81]
materials:
  glass: {density: 2500}
  steel: {density: 7800}
particles:
  - material: glass
    fill:
      region: {type: box, min: [0.001, 0.001, 0.001], max: [0.019, 0.019, 0.012]}
      diameter: {distribution: uniform, min: 0.0025, max: 0.003}
      count: 40
      seed: 3
walls:
  - {name: box, type: box, material: steel, min: [0, 0, -0.001], max: [0.02, 0.02, 0.03]}
  - {name: floor, type: mesh, material: steel, file: constant/floor.stl,
     motion: {type: table, file: constant/motion.txt, axis: [0, 0, 1]}}
interactions:
  - {between: [glass, glass], model: linearSpringDashpot, stiffness: 1000, restitution: 0.6, friction: 0.5}
  - {between: [glass, steel], model: linearSpringDashpot, stiffness: 1000, restitution: 0.6, friction: 0.3}
output:
  restart: {interval: 0.01}
