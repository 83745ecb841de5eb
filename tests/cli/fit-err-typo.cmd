fit fit/typo.yaml
