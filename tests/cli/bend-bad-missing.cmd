bend bend/bad-missing.yaml
