drag bad/design-unknown-key.yaml
