drag bad/design-truncated.yaml
