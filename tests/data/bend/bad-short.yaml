# lab.as_built of a pipe a tenth as long as designed.
name: Gullfaks C-47 build-up, 10 m bent pipe

# The survey of the bend (thesis appendix table, blanks filled: see the
# comments in the file).  Relative to this file.
survey: { file: ../../../designs/c47-buildup-survey.csv }

# The bend to reproduce in the lab (thesis Appendix D: 668.0 m of MD).
section: { from: 740.5 m, to: 1408.5 m }

# The well below the section, top down (thesis Table 1: slant and horizontal).
below:
  - { length: 1829.5 m, inclination: 63.3 deg }
  - { length: 1099.6 m, inclination: 91.5 deg }

field:
  # A uniform 2-3/8 in string, as in thesis Table 5 / Appendix D.  A mixed
  # string is a list, bottom first: [{pipe: .., length: ..}, ...].
  string: 2-3/8 DP 4.85
  # The "using X DP in experiment" blocks of Appendix D.
  candidates: [2-3/8 DP 4.85, 2-7/8 DP 6.85, 3-1/2 DP 9.50, 4 DP 11.85, 4-1/2 DP 13.75]
  friction: 0.25
  # Fitted from Appendix D's forces (doc/validation.md, "The mud": Bf g = 8.68247
  # N/kg at g = 9.81, about 0.90 sg mud); the thesis does not state it.
  buoyancy_factor: 0.88506
  youngs_modulus: 220000 MPa
  gravity: 9.81 m/s^2
  trip: { distance: 30 m, velocity: 0.1 m/s }
  # Thesis Table 3: the section is cased with 20 in N-80 133 ppf casing, ID
  # 18.73 in; the buckling loads use its clearance round the pipe body.
  hole_diameter: 18.73 in

lab:
  bent_pipe_length: 10 m
  casing: { od: 5 in, id: 4.78 in }
  chain_pipes: [2-3/8 DP 4.85, 2-7/8 DP 6.85, 3-1/2 DP 9.50, 4 DP 11.85, 4-1/2 DP 13.75]
  # Appendix D hangs the counterweight over one fixed pulley and uses g = 9.8.
  counterweight: { rigging: fixed-pulley, max_mass: 500 kg, gravity: 9.8 m/s^2 }
  # Soft-string puts 3 of the 24 survey intervals on the low side (the drop
  # at 1024.7-1079.8 m and 1353.6-1381.2 m MD): 12.4 % of the section, above
  # the default 10 %.  The bent pipe keeps that shape, so the lab chain rides
  # low there too; allowed here, and `check` says WARN.
  low_side_max: 0.15
  as_built: bad-short.csv

catalog: drillpipe
