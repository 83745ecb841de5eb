catalog bad/catalog-negative-mass.yaml
