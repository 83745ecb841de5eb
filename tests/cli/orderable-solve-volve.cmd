size ../../designs/volve-f12-buildup.yaml --solve
