catalog bad/catalog-od-overflow.yaml
