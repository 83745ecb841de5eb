simulate sim/accel-1e30.yaml
