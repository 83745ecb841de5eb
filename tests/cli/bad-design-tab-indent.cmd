drag bad/design-tab-indent.yaml
