drag bad/design-duplicate-key.yaml
