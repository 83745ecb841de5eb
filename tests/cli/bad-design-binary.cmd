drag bad/design-binary.yaml
