fit labview/bad/scale-unit.yaml
