bend ../../designs/iscwsa1-buildup.yaml --tolerance
