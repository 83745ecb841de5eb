simulate sim/bad-law.yaml
