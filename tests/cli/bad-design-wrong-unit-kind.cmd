drag bad/design-wrong-unit-kind.yaml
