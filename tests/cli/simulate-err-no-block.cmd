simulate sim/no-block.yaml
