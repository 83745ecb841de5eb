catalog bad/catalog-id-above-od.yaml
