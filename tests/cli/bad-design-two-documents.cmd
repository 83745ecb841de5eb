drag bad/design-two-documents.yaml
