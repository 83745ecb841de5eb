drag bad/design-complex-key.yaml
