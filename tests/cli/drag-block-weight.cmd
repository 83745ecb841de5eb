drag ../../designs/c47-buildup.yaml --pipe '2-3/8 DP 4.85' --set 'field.block_weight=50 kN' --format csv
