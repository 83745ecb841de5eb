simulate sim/c47-field.yaml --field --joint 0.03 --stepper rk8pd
