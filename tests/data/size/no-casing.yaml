# C-47 without lab.casing and without field.trip: bendrig size still sizes
# forces and weights, but check cannot clear any pair (no casing to fit, no
# trip to stay inside of), so it exits 1.
name: C-47 without a lab casing or trip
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
lab:
  chain_pipes: [2-7/8 DP 6.85]
