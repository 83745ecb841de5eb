drag robust/design-witsml-md-50km.yaml
