pipes:
  100 mm BAR: { kind: bar, od: 100 mm, density: 7850 kg/m3, tool_joint_od: 120 mm }
