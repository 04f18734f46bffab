# Ball mill: a lab-scale mill (D = 0.3 m inside the shell, L = 0.1 m) with eight lifter bars,
# charged with ~550 steel balls of 12-16 mm, turning at 75 % of the critical speed
# omega_c = sqrt(g / (R - r)). The shell with its lifters and end walls is generated from the
# numbers below (walls[0], type mill) and written to constant/mill.stl for ParaView.
# The wallForces function object records the torque on the shell and the power its drive
# delivers (net power, as plants report it); ./Allrun prints the mean and plots power.png.
# wallStresses (named liner) writes the shell's time-averaged stresses and impact / shear power
# per triangle for ParaView; ./Allrun renders the shear power to liner.png when ParaView is there.
time:
  endTime: 4.0
  stepsPerCollision: 20

gravity: [0, 0, -9.81]

materials:
  steel: {density: 7800}
  liner: {density: 7800}

particles:
  - material: steel
    fill:
      region: {type: cylinder, base: [0, -0.045, 0], axis: [0, 1, 0], radius: 0.12, length: 0.09}
      diameter: {distribution: uniform, min: 0.012, max: 0.016}
      count: 550
      seed: 7

walls:
  - name: mill
    type: mill
    material: liner
    diameter: 0.3
    length: 0.1
    centre: [0, 0, 0]
    axis: [0, 1, 0]
    lifters: {count: 8, height: 0.015, topWidth: 0.015, faceAngle: 15}
    writeStl: constant/mill.stl
    motion: {type: rotation, criticalSpeedFraction: 0.75}

interactions:
  - between: [steel, steel]
    model: linearSpringDashpot
    stiffness: 2.0e5
    restitution: 0.3
    friction: 0.5
  - between: [steel, liner]
    model: linearSpringDashpot
    stiffness: 2.0e5
    restitution: 0.3
    friction: 0.5

output:
  particles: {interval: 0.05}
  restart: {interval: 1.0}
  log: {interval: 0.5}

functions:
  power: {type: wallForces, interval: 0.01}
  energy: {type: energy, interval: 0.01}
  liner: {type: wallStresses, interval: 1.0}   # per-triangle stresses and wear energies
  # collision energy spectra of ball-ball and ball-liner collisions once the charge has turned
  # over (from 2 s): rates above E per second, and per-bin histograms
  # and where the energy goes: the dissipation power per m^3 over the mill's cross-section
  spectra:
    type: collisionSpectra
    interval: 1.0
    timeStart: 2.0
    energyRange: [1e-9, 1.0]
    field: {cells: {type: cylinder, origin: [0, -0.051, 0], axis: [0, 1, 0], radius: 0.152, length: 0.102, divisions: [16, 72, 1]}}
  # liner wear: abrasion (Archard) and impact (Finnie) per triangle once the charge has
  # turned over (from 1 s); every 0.5 s the worn depth, ten million-fold (3 s of mill time for
  # some 350 days of a liner's), moves the lifters' surface, and the charge works on the worn
  # shape; the lifters' profile across the mill's middle is written at every record
  wear:
    type: wear
    interval: 0.5
    timeStart: 1.0
    walls: [mill]
    archard: {coefficient: 1.0e-13}
    finnie: {coefficient: 1.0e-12}
    evolve: {interval: 0.5, acceleration: 1.0e7}
    profile: {point: [0, 0.05, 0], normal: [0, 1, 0]}
