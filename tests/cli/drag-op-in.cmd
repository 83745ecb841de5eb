drag ../../designs/c47-buildup.yaml --op in --pipe '4 DP 11.85' --compare
