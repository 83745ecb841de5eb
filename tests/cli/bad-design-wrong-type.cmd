drag bad/design-wrong-type.yaml
