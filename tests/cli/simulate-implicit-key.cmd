simulate sim/implicit.yaml --format json
