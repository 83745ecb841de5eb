bend bend/as-built.yaml
