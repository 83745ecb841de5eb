drag design/bad-friction.yaml
