drag bad/design-deep-nesting.yaml
