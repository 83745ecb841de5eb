drag bad/design-syntax.yaml
