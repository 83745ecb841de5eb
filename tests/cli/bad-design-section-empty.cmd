drag bad/design-section-empty.yaml
