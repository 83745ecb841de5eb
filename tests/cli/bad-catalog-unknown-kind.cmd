catalog bad/catalog-unknown-kind.yaml
