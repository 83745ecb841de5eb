drag bad/design-bad-escape.yaml
