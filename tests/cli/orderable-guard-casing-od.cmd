check orderable/bad-casing-od.yaml
