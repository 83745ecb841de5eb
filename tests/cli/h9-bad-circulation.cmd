check h9/bad-circulation.yaml
