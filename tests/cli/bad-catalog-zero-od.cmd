catalog bad/catalog-zero-od.yaml
