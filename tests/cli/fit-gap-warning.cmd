fit fit/gap.yaml
