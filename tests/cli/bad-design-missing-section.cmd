drag bad/design-missing-section.yaml
