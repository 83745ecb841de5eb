size ../../designs/iscwsa1-buildup.yaml --model chord
