drag bad/design-1e400.yaml
