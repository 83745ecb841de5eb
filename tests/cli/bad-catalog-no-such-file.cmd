catalog bad/no-such-catalog.yaml
