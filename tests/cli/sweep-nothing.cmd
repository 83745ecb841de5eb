sweep ../../designs/c47-buildup.yaml
