drag bad/design-section-outside.yaml
