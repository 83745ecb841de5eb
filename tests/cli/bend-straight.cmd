bend bend/straight.yaml --tolerance
