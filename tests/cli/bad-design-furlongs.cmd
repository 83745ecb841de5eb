drag bad/design-furlongs.yaml
