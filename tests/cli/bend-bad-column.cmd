bend bend/bad-column.yaml
