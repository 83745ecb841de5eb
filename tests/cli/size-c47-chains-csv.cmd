size ../../designs/c47-buildup.yaml --model chord --format csv --table chains
