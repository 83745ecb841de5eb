# A straight section (30 deg slant, no bend): a bend schedule of no bends, only the tail.
name: straight slant
survey: { file: straight-survey.csv }
section: { from: 300 m, to: 800 m }
field:
  string: 2-3/8 DP 4.85
  friction: 0.25
  youngs_modulus: 210000 MPa
  gravity: 9.81 m/s^2
  trip: { distance: 30 m, velocity: 0.1 m/s }
lab:
  bent_pipe_length: 10 m
  casing: { od: 5 in, id: 4.78 in }
catalog: drillpipe
