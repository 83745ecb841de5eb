fit sim/continuous.yaml
