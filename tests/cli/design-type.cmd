drag design/bad-type.yaml
