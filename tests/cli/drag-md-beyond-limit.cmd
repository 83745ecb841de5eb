drag robust/design-md-1e12.yaml
