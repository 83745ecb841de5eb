sweep ../../designs/c47-buildup.yaml --vary field.friction=0x0:1:0.5
