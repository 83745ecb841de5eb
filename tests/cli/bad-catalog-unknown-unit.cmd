catalog bad/catalog-unknown-unit.yaml
