drag bad/design-unknown-catalog.yaml
