sweep ../../designs/c47-buildup.yaml --vary field.friction=0.3:0.1:0.1
