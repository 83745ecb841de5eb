catalog bad/catalog-alias-bomb.yaml
