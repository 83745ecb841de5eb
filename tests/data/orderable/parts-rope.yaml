# C-47 (designs/c47-buildup.yaml, one pair): a 4 mm rope of fill 0.55 and 100 GPa: its own stiffness and the springs in series (issue 13 item 6).
name: C-47, parts-rope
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
  low_side_max: 0.15
  counterweight: { rigging: fixed-pulley, max_mass: 500 kg, gravity: 9.8 m/s^2 }
  wireline: { rope_diameter: 4 mm, fill: 0.55, modulus: 100 GPa }
