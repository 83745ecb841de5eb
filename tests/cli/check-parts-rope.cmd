check orderable/parts-rope.yaml
