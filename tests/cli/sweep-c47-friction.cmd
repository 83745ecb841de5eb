sweep ../../designs/c47-buildup.yaml --vary field.friction=0.15:0.40:0.05
