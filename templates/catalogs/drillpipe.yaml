# bendrig pipe catalog: drillpipe, heavy-weight, collars, casing, tubing,
# and solid round bar stock for lab chain blocks.
#
# Each key under `pipes` is the id a design uses (`field.string`,
# `field.candidates`, `lab.chain_pipes`).  Keys of an entry (see
# bendrig-design(5)):
#   kind            drillpipe | heavy-weight | collar | casing | tubing | bar
#   od, id          body outside / inside diameter (a bar is solid: no id, or 0)
#   nominal_weight  nominal weight per length (ppf is exactly 1.48816394 kg/m)
#   mass            linear mass used for the string weight (default:
#                   nominal_weight; without either, plain-end: density x area)
#   density         of the material, default steel 7850 kg/m3; the bars state it
#   area, second_moment   derived from od and id unless given
#   youngs_modulus  default: the design's field.youngs_modulus
#   yield_strength, grade, note   optional; a drillpipe grade of API Spec
#                   5DP (E-75, X-95, G-105, S-135: minimum yield 75, 95,
#                   105, 135 ksi) gives yield_strength, and the body tensile
#                   limit yield x area that drag, broomstick and check compare
#                   the pull-out tension with.  Every drillpipe entry here is
#                   E-75, the lowest grade, so the margin errs low: copy the
#                   entry with the string's own grade when it is higher.
#   tool_joint_od   OD of the tool joint or upset; a lab block cut from the
#                   pipe must pass the casing with it.  Given where the
#                   entry's mass includes the tool joints (heavy-weight, the
#                   thesis's 5 DP 19.50); the drillpipe entries weigh the
#                   nominal body weight, so their blocks are cut from the
#                   body and they have none.  Collars have no upset, a bar has
#                   no tool joint (it is refused on a bar).
#   drift           drift diameter of casing and tubing (none on a bar; default: API 5CT,
#                   ID - 1/8 in below 9-5/8 in OD, 5/32 in to 13-3/8 in,
#                   3/16 in above)
#
# Sources: API Spec 5DP / RP 7G nominal sizes (body od, id, nominal weight);
# the thesis's Table 4 (the five test pipes), Table 2 and Table 3 (5 in and
# 6-5/8 in pipe of well C-47).
description: API drillpipe sizes 2-3/8 to 6-5/8 in, plus the pipes of the thesis and steel round bar 40 to 150 mm
pipes:
  # Thesis Table 4 (and API): the five candidate pipes.  Table 4 prints
  # kg/m rounded from ppf * 1.488 (7.22, 10.19, 14.14, 17.63, 20.46); the
  # catalog uses the exact factor.  The 4 in 11.85 ppf ID is the API 3.476 in
  # (Table 4's 3.478 is a typo: its own 1984 mm2 area matches 3.476).
  2-3/8 DP 4.85:  { kind: drillpipe, od: 2.375 in, id: 1.995 in, nominal_weight: 4.85 ppf, grade: E-75 }
  2-3/8 DP 6.65:  { kind: drillpipe, od: 2.375 in, id: 1.815 in, nominal_weight: 6.65 ppf, grade: E-75 }
  2-7/8 DP 6.85:  { kind: drillpipe, od: 2.875 in, id: 2.441 in, nominal_weight: 6.85 ppf, grade: E-75 }
  2-7/8 DP 10.40: { kind: drillpipe, od: 2.875 in, id: 2.151 in, nominal_weight: 10.40 ppf, grade: E-75 }
  3-1/2 DP 9.50:  { kind: drillpipe, od: 3.5 in, id: 2.992 in, nominal_weight: 9.50 ppf, grade: E-75 }
  3-1/2 DP 13.30: { kind: drillpipe, od: 3.5 in, id: 2.764 in, nominal_weight: 13.30 ppf, grade: E-75 }
  3-1/2 DP 15.50: { kind: drillpipe, od: 3.5 in, id: 2.602 in, nominal_weight: 15.50 ppf, grade: E-75 }
  4 DP 11.85:     { kind: drillpipe, od: 4 in, id: 3.476 in, nominal_weight: 11.85 ppf, grade: E-75 }
  4 DP 14.00:     { kind: drillpipe, od: 4 in, id: 3.340 in, nominal_weight: 14.00 ppf, grade: E-75 }
  4 DP 15.70:     { kind: drillpipe, od: 4 in, id: 3.240 in, nominal_weight: 15.70 ppf, grade: E-75 }
  4-1/2 DP 13.75: { kind: drillpipe, od: 4.5 in, id: 3.958 in, nominal_weight: 13.75 ppf, grade: E-75 }
  4-1/2 DP 16.60: { kind: drillpipe, od: 4.5 in, id: 3.826 in, nominal_weight: 16.60 ppf, grade: E-75 }
  4-1/2 DP 20.00: { kind: drillpipe, od: 4.5 in, id: 3.640 in, nominal_weight: 20.00 ppf, grade: E-75 }
  5 DP 16.25:     { kind: drillpipe, od: 5 in, id: 4.408 in, nominal_weight: 16.25 ppf, grade: E-75 }
  # Thesis Table 2: 5 in pipe in well C-47 weighs 31.06 kg/m (with tool
  # joints), its cross-section 3401 mm2 matches the 19.50 ppf body.
  5 DP 19.50:     { kind: drillpipe, grade: E-75, od: 5 in, id: 4.276 in, nominal_weight: 19.50 ppf, mass: 31.06 kg/m,
                    tool_joint_od: 6.625 in,
                    note: "mass from thesis Table 2 (with tool joints); NC50 tool joint 6-5/8 in" }
  5 DP 25.60:     { kind: drillpipe, od: 5 in, id: 4.000 in, nominal_weight: 25.60 ppf, grade: E-75 }
  5-1/2 DP 21.90: { kind: drillpipe, od: 5.5 in, id: 4.778 in, nominal_weight: 21.90 ppf, grade: E-75 }
  5-1/2 DP 24.70: { kind: drillpipe, od: 5.5 in, id: 4.670 in, nominal_weight: 24.70 ppf, grade: E-75 }
  6-5/8 DP 25.20: { kind: drillpipe, od: 6.625 in, id: 5.965 in, nominal_weight: 25.20 ppf, grade: E-75 }
  6-5/8 DP 27.70: { kind: drillpipe, od: 6.625 in, id: 5.901 in, nominal_weight: 27.70 ppf, grade: E-75 }
  # Thesis Table 3 / Appendix D: "DP 6-5/8 in, weight 29.41 ppf, ID 5.965 in"
  # (43.76 kg/m in Table 2).  Table 2's cross-section 4593 mm2 is the
  # 5.901 in ID body (27.70 ppf), not 5.965 in; kept as printed.
  6-5/8 DP 29.41: { kind: drillpipe, grade: E-75, od: 6.625 in, id: 5.965 in, nominal_weight: 29.41 ppf, area: 4593 mm2,
                    note: "as used in the thesis (Table 2, 3)" }

  # Heavy-weight drillpipe (body dimensions, approximate weight with tool
  # joints and centre upset; tool joint OD of the usual connection: NC38,
  # NC40, NC50).
  3-1/2 HWDP 25.30: { kind: heavy-weight, od: 3.5 in, id: 2.0625 in, nominal_weight: 25.30 ppf,
                      tool_joint_od: 4.75 in }
  4 HWDP 29.70:     { kind: heavy-weight, od: 4 in, id: 2.5625 in, nominal_weight: 29.70 ppf,
                      tool_joint_od: 5.25 in }
  5 HWDP 49.30:     { kind: heavy-weight, od: 5 in, id: 3.0 in, nominal_weight: 49.30 ppf,
                      tool_joint_od: 6.5 in }

  # Drill collars: plain-end steel mass from od and id.
  4-3/4 DC:       { kind: collar, od: 4.75 in, id: 2.25 in }
  6-1/2 DC:       { kind: collar, od: 6.5 in, id: 2.8125 in }
  8 DC:           { kind: collar, od: 8 in, id: 2.8125 in }

  # Casing and tubing.
  20 CSG 133:     { kind: casing, od: 20 in, id: 18.730 in, nominal_weight: 133 ppf, grade: N-80,
                    yield_strength: 551.6 MPa, drift: 18.542 in, note: "thesis Table 3; API 5CT drift" }
  5 CSG 18.00:    { kind: casing, od: 5 in, id: 4.276 in, nominal_weight: 18.00 ppf, drift: 4.151 in }
  5-1/2 CSG 17.00: { kind: casing, od: 5.5 in, id: 4.892 in, nominal_weight: 17.00 ppf,
                     drift: 4.767 in }
  2-3/8 TBG 4.70: { kind: tubing, od: 2.375 in, id: 1.995 in, nominal_weight: 4.70 ppf }
  2-7/8 TBG 6.50: { kind: tubing, od: 2.875 in, id: 2.441 in, nominal_weight: 6.50 ppf }

  # Solid round bar stock for lab chain blocks (no bore, no tool joint): hot
  # rolled steel round bar, EN 10060 nominal diameters, S355J2 to EN 10025-2
  # with its minimum yield for the diameter (345 MPa to 40 mm, 335 to 63 mm,
  # 325 to 80 mm, 315 to 100 mm, 295 to 150 mm).  The mass is the density
  # times the section: rho pi d^2 / 4 (steel 7850 kg/m3: 100 mm is 61.65 kg/m),
  # much more per metre than any pipe of the same OD, so a heavy field string
  # still gets blocks that pass a slim lab casing.  Not a field string.
  40 mm BAR:    { kind: bar, od: 40 mm, density: 7850 kg/m3, grade: S355J2, yield_strength: 345 MPa }
  45 mm BAR:    { kind: bar, od: 45 mm, density: 7850 kg/m3, grade: S355J2, yield_strength: 335 MPa }
  50 mm BAR:    { kind: bar, od: 50 mm, density: 7850 kg/m3, grade: S355J2, yield_strength: 335 MPa }
  55 mm BAR:    { kind: bar, od: 55 mm, density: 7850 kg/m3, grade: S355J2, yield_strength: 335 MPa }
  60 mm BAR:    { kind: bar, od: 60 mm, density: 7850 kg/m3, grade: S355J2, yield_strength: 335 MPa }
  63 mm BAR:    { kind: bar, od: 63 mm, density: 7850 kg/m3, grade: S355J2, yield_strength: 335 MPa }
  65 mm BAR:    { kind: bar, od: 65 mm, density: 7850 kg/m3, grade: S355J2, yield_strength: 325 MPa }
  70 mm BAR:    { kind: bar, od: 70 mm, density: 7850 kg/m3, grade: S355J2, yield_strength: 325 MPa }
  75 mm BAR:    { kind: bar, od: 75 mm, density: 7850 kg/m3, grade: S355J2, yield_strength: 325 MPa }
  80 mm BAR:    { kind: bar, od: 80 mm, density: 7850 kg/m3, grade: S355J2, yield_strength: 325 MPa }
  85 mm BAR:    { kind: bar, od: 85 mm, density: 7850 kg/m3, grade: S355J2, yield_strength: 315 MPa }
  90 mm BAR:    { kind: bar, od: 90 mm, density: 7850 kg/m3, grade: S355J2, yield_strength: 315 MPa }
  95 mm BAR:    { kind: bar, od: 95 mm, density: 7850 kg/m3, grade: S355J2, yield_strength: 315 MPa }
  100 mm BAR:   { kind: bar, od: 100 mm, density: 7850 kg/m3, grade: S355J2, yield_strength: 315 MPa }
  105 mm BAR:   { kind: bar, od: 105 mm, density: 7850 kg/m3, grade: S355J2, yield_strength: 295 MPa }
  110 mm BAR:   { kind: bar, od: 110 mm, density: 7850 kg/m3, grade: S355J2, yield_strength: 295 MPa }
  115 mm BAR:   { kind: bar, od: 115 mm, density: 7850 kg/m3, grade: S355J2, yield_strength: 295 MPa }
  120 mm BAR:   { kind: bar, od: 120 mm, density: 7850 kg/m3, grade: S355J2, yield_strength: 295 MPa }
  125 mm BAR:   { kind: bar, od: 125 mm, density: 7850 kg/m3, grade: S355J2, yield_strength: 295 MPa }
  130 mm BAR:   { kind: bar, od: 130 mm, density: 7850 kg/m3, grade: S355J2, yield_strength: 295 MPa }
  140 mm BAR:   { kind: bar, od: 140 mm, density: 7850 kg/m3, grade: S355J2, yield_strength: 295 MPa }
  150 mm BAR:   { kind: bar, od: 150 mm, density: 7850 kg/m3, grade: S355J2, yield_strength: 295 MPa }
