drag bad/design-bom.yaml
