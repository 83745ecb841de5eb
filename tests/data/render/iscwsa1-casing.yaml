# designs/iscwsa1-buildup.yaml with its lab casing from the catalog (lab.casing.pipe), for
# the report's bill (issue 14: nominal size and weight, tests/cli/report-pages.sh).
# A second worked design: the first build-up of ISCWSA test well No. 1, a
# public North Sea extended-reach well profile.
#
# Source of the survey (iscwsa1-survey.csv): the ISCWSA test-well
# definitions in Williamson, H.S., "Accuracy Prediction for Directional
# Measurement While Drilling", SPE Drilling & Completion 15(4), December 2000
# (SPE-67616-PA): vertical to 1200 m MD, build at 2 deg/30 m to 60 deg at
# 2100 m, azimuth 75 deg, hold to 5100 m, build at 3 deg/30 m to 90 deg at
# 5400 m, horizontal to 8000 m.  The survey file interpolates stations along
# those arcs (see its header).
#
# Everything else (string, mud, friction, lab rig) is an illustrative choice
# for this example, not part of the published profile.  Unlike C-47 the well
# below the section comes from the survey itself (no `below:` key), and the
# bend starts vertical, so the lab bent pipe goes from 0 to 60 deg.
name: ISCWSA No. 1 first build-up, 10 m bent pipe
survey: { file: ../../../designs/iscwsa1-survey.csv }
section: { from: 1200 m, to: 2100 m }          # 0 -> 60 deg at 2 deg/30 m
field:
  string: 3-1/2 DP 9.50
  candidates: [2-3/8 DP 4.85, 2-7/8 DP 6.85, 3-1/2 DP 9.50]
  friction: 0.2
  mud_density: 1.25 sg
  youngs_modulus: 207000 MPa
  gravity: 9.81 m/s^2
  trip: { distance: 28.5 m, velocity: 0.2 m/s }  # one stand; RTDD velocity of thesis ch. 3.2
lab:
  bent_pipe_length: 10 m
  casing: { pipe: 5-1/2 CSG 17.00 }
  # as designs/iscwsa1-buildup.yaml: the two chains `size --solve` found for
  # the 3-1/2 in field string (issue 13), so a pair passes and p6 has a bill
  chain_pipes: [2-7/8 DP 6.85, 3-1/2 DP 9.50, 4 DP 11.85, 4 DP 15.70, 3-1/2 DP 15.50]
  counterweight: { rigging: fixed-pulley, max_mass: 600 kg, gravity: 9.81 m/s^2 }
catalog: drillpipe
