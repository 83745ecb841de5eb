fit labview/runs.yaml
