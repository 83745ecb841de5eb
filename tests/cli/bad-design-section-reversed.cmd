drag bad/design-section-reversed.yaml
