drag design/bad-bf.yaml
