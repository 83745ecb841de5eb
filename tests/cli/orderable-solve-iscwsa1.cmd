size ../../designs/iscwsa1-buildup.yaml --solve
