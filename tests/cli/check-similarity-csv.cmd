check ../../designs/c47-buildup.yaml --format csv --table similarity
