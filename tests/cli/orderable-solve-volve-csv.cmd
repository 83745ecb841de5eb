size ../../designs/volve-f12-buildup.yaml --solve --format csv --units field
