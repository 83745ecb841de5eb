check keys/bad-min-clearance.yaml
