check orderable/bad-rope-diameter.yaml
