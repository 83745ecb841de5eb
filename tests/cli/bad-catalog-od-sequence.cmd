catalog bad/catalog-od-sequence.yaml
