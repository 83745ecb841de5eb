simulate sim/missing.yaml
