size robust/mud-no-unit.yaml
