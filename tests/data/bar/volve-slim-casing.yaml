# Issue 27 item 7's case: the Volve 15/9-F-12 build section (5 DP 19.50,
# 31.06 kg/m) in an API 5-1/2 in 17.00 ppf lab casing (drift 4.767 in =
# 121.08 mm, so blocks of at most 118.08 mm with the 3 mm clearance), with
# drillpipe chain candidates and the 4-3/4 in collar (120.65 mm, too wide).
# No candidate meets the solve; solid round bar does.
name: Volve F-12 in 5-1/2 in 17 ppf casing, drillpipe chain candidates
survey: { file: ../../../designs/volve-f12-survey.csv }
section: { from: 2650 m, to: 3030 m }
field:
  string: 5 DP 19.50
  friction: 0.25
  mud_density: 1.30 sg
  youngs_modulus: 207000 MPa
  gravity: 9.81 m/s^2
  trip: { distance: 30 m, velocity: 0.1 m/s }
lab:
  bent_pipe_length: 10 m
  casing: { pipe: 5-1/2 CSG 17.00 }
  chain_pipes: [3-1/2 DP 15.50, 4 DP 15.70, 4-1/2 DP 20.00, 5 DP 19.50, 4-3/4 DC]
  counterweight: { rigging: fixed-pulley, max_mass: 500 kg, gravity: 9.81 m/s^2 }
  low_side_max: 0.75
catalog: drillpipe
