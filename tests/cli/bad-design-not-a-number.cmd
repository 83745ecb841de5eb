drag bad/design-not-a-number.yaml
