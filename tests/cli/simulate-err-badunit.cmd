simulate sim/badunit.yaml
