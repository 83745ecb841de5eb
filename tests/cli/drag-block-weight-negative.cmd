drag ../../designs/c47-buildup.yaml --set 'field.block_weight=-5 kN'
