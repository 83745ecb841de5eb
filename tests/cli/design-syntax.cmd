drag design/bad-syntax.yaml
