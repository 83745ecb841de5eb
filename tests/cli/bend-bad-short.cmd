check bend/bad-short.yaml
