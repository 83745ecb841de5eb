drag bad/design-scalar.yaml
