drag bad/design-negative-lab-length.yaml
