size ../../designs/c47-buildup.yaml --format xlsx -o -
