simulate sim/printed-bug.yaml --format json
