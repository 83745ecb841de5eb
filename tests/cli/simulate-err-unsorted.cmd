simulate sim/unsorted.yaml
