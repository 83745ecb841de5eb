check orderable/parts-rigid-links.yaml
