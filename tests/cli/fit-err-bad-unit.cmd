fit fit/badunit.yaml
