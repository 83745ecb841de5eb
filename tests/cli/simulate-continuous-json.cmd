simulate sim/continuous.yaml --format json
