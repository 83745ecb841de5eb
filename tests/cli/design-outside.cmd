drag design/bad-outside.yaml
