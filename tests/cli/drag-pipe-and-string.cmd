drag ../../designs/c47-buildup.yaml --pipe '4 DP 11.85' --string
