# A third worked design, from a public survey: the build section of Volve
# 15/9-F-12 (Equinor Volve data set, Equinor Open Data Licence; the survey
# file names where it was taken from), tripped out with a 5 in drillpipe.
#
# The section: MD 2650 to 3030 m, 31 -> 53.4 deg at about 2 deg/30 m, the
# azimuth turning 8 deg (112 -> 104 deg); the well below comes from the
# survey (the 53.4 deg tangent to 3438 m).  The string, mud, friction and
# lab rig are an illustrative choice, not part of the published data.
#
# What makes it instructive: the 5 in string is heavy (31.06 kg/m), and the
# chain's blocks must weigh what it weighs in the bend, fit the lab casing's
# drift and, with the springs between them, fit in the 10 m bent pipe after
# the trip.  No drillpipe does: `bendrig size --solve` on this file says the
# chain needs more than the field pipe's 31 kg/m within a 4.769 in block OD
# (the drift less 3 mm).  No drillpipe that slim is that heavy; the
# 3-1/2 HWDP 25.30 (37.65 kg/m) is cut with its 4.75 in tool joint, which
# leaves blocks so short that the springs between them need 53.69 kg/m; the
# 4-3/4 in collar (69.61 kg/m, 6 blocks) meets it.  So the chain candidates
# below are the three heaviest slim drillpipes and the HWDP, which FAIL
# `inside`, and the collar the solve found, which passes.
name: Volve F-12 with drillpipe chains only (no pair passes)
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
  # API 5-1/2 in 14.00 ppf casing: wall 0.244 in, ID 5.012 in, API drift
  # 4.887 in (5-1/2 in 17 ppf, drift 4.767 in, leaves a 3-1/2 HWDP tool joint
  # 0.017 in and no collar)
  casing: { od: 5.5 in, id: 5.012 in }
  chain_pipes: [3-1/2 DP 15.50, 4 DP 15.70, 4-1/2 DP 20.00, 4 HWDP 29.70]
  counterweight: { rigging: fixed-pulley, max_mass: 500 kg, gravity: 9.81 m/s^2 }
  # The 408 m of string below the section pull too little for T/R to beat
  # w sin(inc): the 5 in string rides the low side over 71 % of this build
  # (10 of its 14 intervals).  The bent pipe keeps the shape and the lab
  # forces are the field's / factor, so the chain rides low in the same
  # places; allowed here (C-47 allows its 12.4 %), and `check` says WARN.
  low_side_max: 0.75
catalog: drillpipe
