simulate sim/measured.yaml --format json
