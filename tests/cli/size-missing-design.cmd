size size/missing.yaml
