catalog bad/catalog-unknown-entry-key.yaml
