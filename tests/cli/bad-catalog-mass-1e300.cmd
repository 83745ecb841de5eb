catalog bad/catalog-mass-1e300.yaml
