drag design/no-such-design.yaml
