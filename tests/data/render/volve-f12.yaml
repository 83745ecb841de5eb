# A Volve-like long survey with a short build section (issue 14): the
# 124-station 15/9-F-12 survey, the build from MD 2650 to 3030 m (31 -> 53 deg,
# turning back toward the wellhead), a 5 in string, downscaled to a 10 m bent
# pipe.  For the report tests: one appendix page for a long survey.
name: Volve 15/9-F-12 build section MD 2650-3030 m, 5 in string
survey: { file: volve-f12-survey.csv }
section: { from: 2650 m, to: 3030 m }
below:
  - { length: 408 m, inclination: 53.43 deg }
field:
  string: 5 DP 19.50
  candidates: [5 DP 19.50]
  friction: 0.25
  buoyancy_factor: 0.85
  youngs_modulus: 207000 MPa
  gravity: 9.81 m/s^2
  trip: { distance: 30 m, velocity: 0.1 m/s }
lab:
  bent_pipe_length: 10 m
  casing: { od: 5 in, id: 4.78 in }
  chain_pipes: [2-3/8 DP 4.85, 2-7/8 DP 6.85, 3-1/2 DP 9.50, 4 DP 11.85]
  counterweight: { rigging: fixed-pulley, max_mass: 500 kg, gravity: 9.8 m/s^2 }
catalog: drillpipe
