drag bad/design-friction-1.4.yaml
