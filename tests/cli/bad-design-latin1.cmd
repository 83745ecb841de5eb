drag bad/design-latin1.yaml
