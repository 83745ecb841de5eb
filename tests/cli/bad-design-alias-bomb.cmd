drag bad/design-alias-bomb.yaml
