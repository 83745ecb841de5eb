drag bad/design-recursive-alias.yaml
