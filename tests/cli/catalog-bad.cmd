catalog design/bad-catalog.yaml
