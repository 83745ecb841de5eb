# Fixed catalog for fuzz-design (`catalog: catalog.yaml`).
pipes:
  A: { kind: drillpipe, od: 2.375 in, id: 1.995 in, nominal_weight: 4.85 ppf }
  B: { kind: collar, od: 4.75 in, id: 2.25 in, mass: 50 kg/m }
