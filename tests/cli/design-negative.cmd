drag design/bad-negative.yaml
