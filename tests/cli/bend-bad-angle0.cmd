bend bend/bad-angle0.yaml
