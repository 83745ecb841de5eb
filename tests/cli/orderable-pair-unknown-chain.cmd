check ../../designs/c47-buildup.yaml --pair "2-3/8 DP 4.85,5 DP 19.50"
