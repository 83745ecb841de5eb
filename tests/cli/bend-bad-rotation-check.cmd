check bend/bad-rotation.yaml
