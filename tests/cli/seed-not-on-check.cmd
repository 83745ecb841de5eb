check ../../designs/c47-buildup.yaml --seed 3
