drag design/bad-unknown-key.yaml
