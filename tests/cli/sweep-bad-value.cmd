sweep ../../designs/c47-buildup.yaml --vary field.friction=0.1:1.5:0.7
