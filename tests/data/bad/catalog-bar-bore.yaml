pipes:
  100 mm BAR: { kind: bar, od: 100 mm, id: 40 mm, density: 7850 kg/m3 }
