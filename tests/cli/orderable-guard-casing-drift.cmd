check orderable/bad-casing-drift.yaml
