drag bad/design-unknown-pipe.yaml
