fit labview/bad/unknown-key.yaml
