catalog bad/catalog-unknown-top-key.yaml
