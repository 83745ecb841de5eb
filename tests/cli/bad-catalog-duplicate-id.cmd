catalog bad/catalog-duplicate-id.yaml
