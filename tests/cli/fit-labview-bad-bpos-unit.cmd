fit labview/bad/bpos-unit.yaml
