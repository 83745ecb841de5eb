bend bend/bad-rotation.yaml
