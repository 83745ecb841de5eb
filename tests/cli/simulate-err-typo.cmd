simulate sim/typo.yaml
