bend bend/bad-bending.yaml
