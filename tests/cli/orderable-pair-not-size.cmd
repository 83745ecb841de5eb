size ../../designs/c47-buildup.yaml --pair "2-3/8 DP 4.85,2-7/8 DP 6.85"
