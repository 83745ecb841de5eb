catalog bad/catalog-pipes-sequence.yaml
