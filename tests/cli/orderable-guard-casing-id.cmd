check orderable/bad-casing-id.yaml
