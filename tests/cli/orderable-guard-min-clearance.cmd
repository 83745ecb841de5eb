check orderable/bad-min-clearance.yaml
