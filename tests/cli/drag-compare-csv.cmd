drag ../../designs/c47-buildup.yaml --compare --format csv
