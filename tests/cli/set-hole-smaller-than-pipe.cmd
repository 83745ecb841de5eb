size ../../designs/c47-buildup.yaml --set 'field.hole_diameter=1 mm'
