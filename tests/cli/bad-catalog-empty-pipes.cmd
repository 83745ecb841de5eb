catalog bad/catalog-empty-pipes.yaml
