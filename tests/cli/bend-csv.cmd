bend ../../designs/c47-buildup.yaml --format csv
