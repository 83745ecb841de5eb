simulate sim/damping-list.yaml
