size ../../designs/c47-buildup.yaml --solve --format json
