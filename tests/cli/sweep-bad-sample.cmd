sweep ../../designs/c47-buildup.yaml --sample 'field.friction=normal(0.2)'
