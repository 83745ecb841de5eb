fit labview/bad/despike-even.yaml
