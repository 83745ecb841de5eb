base: &b { kind: drillpipe, od: 3.5 in, id: 2.992 in }
pipes:
  X: *b
  Y: { kind: casing, od: 7 in, id: 6.276 in, area: 12 in2, second_moment: 10 in4, youngs_modulus: 30000 psi, yield_strength: 80 ksi, tool_joint_od: 8 in, grade: L-80, note: hi }
