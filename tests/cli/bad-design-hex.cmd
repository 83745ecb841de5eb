drag bad/design-hex.yaml
