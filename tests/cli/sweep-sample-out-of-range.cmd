sweep ../../designs/c47-buildup.yaml --sample 'field.friction=normal(0.25,0.2)' --samples 50 --seed 3
