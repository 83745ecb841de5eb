drag bad/design-empty.yaml
