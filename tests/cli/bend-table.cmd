bend ../../designs/c47-buildup.yaml --tolerance
