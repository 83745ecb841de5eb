fit fit/small.yaml
