check orderable/parts-rope-too-soft.yaml
