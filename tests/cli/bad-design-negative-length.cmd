drag bad/design-negative-length.yaml
