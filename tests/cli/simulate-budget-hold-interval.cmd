simulate budget/hold-interval.yaml
