fit labview/bad/group.yaml
