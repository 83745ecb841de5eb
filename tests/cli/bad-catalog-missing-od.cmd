catalog bad/catalog-missing-od.yaml
