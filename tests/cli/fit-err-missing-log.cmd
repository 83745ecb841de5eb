fit fit/missing.yaml
