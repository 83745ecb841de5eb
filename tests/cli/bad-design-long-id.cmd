drag bad/design-long-id.yaml
