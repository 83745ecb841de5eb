design ../../designs/c47-buildup.yaml --format json -o $TMP/D
