# Item 7 of issue 13: no pair passes and the design has a simulation block of
# `chain: lab`.  The main job still writes the sizing, the report and the
# layout (no hkl.csv: there is no chain to simulate) and exits 1.
name: C-47 with three rigid 2.36 m blocks and a simulation block (no pair passes)
survey: { file: ../../../designs/c47-buildup-survey.csv }
section: { from: 740.5 m, to: 1408.5 m }
below:
  - { length: 1829.5 m, inclination: 63.3 deg }
  - { length: 1099.6 m, inclination: 91.5 deg }
field:
  string: 2-3/8 DP 4.85
  candidates: [2-3/8 DP 4.85]
  friction: 0.25
  buoyancy_factor: 0.88506
  youngs_modulus: 220000 MPa
  gravity: 9.81 m/s^2
  trip: { distance: 30 m, velocity: 0.1 m/s }
lab:
  bent_pipe_length: 10 m
  casing: { od: 5 in, id: 4.78 in }
  chain_pipes: [2-7/8 DP 6.85]
  blocks: 3
  counterweight: { rigging: fixed-pulley, max_mass: 500 kg, gravity: 9.8 m/s^2 }
catalog: drillpipe
simulation:
  chain: lab
  damping: 300 N*s/m
  friction: { law: resisting }
  block: { still_until: 10 s, accelerate_until: 13 s, acceleration: 0.0005 m/s^2, end: 30 s }
  output_interval: 0.1 s
