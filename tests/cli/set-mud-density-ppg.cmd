size ../../designs/c47-buildup.yaml --set field.mud_density=10.5
