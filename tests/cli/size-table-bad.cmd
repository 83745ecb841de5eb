size ../../designs/c47-buildup.yaml --format csv --table pairs
