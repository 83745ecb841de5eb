simulate sim/block-mass-tiny.yaml
