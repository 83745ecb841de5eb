drag bad/design-crlf.yaml
