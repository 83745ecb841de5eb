catalog bad/catalog-od-huge.yaml
