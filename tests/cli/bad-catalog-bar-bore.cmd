catalog bad/catalog-bar-bore.yaml
