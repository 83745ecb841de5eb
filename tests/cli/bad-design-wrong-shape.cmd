drag bad/design-wrong-shape.yaml
