fit fit/dup.yaml
