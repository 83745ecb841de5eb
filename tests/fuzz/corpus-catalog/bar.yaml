pipes:
  100 mm BAR: { kind: bar, od: 100 mm, density: 7850 kg/m3, grade: S355J2, yield_strength: 315 MPa }
  50 mm AL: { kind: bar, od: 50 mm, id: 0 mm, density: 2700 kg/m3 }
