check orderable/parts-counterweight-capstan.yaml
