drag bad/design-huge-int.yaml
