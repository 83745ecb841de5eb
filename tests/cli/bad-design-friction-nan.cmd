drag bad/design-friction-nan.yaml
