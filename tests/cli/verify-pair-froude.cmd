verify ../../designs/c47-buildup.yaml --scaling froude --format json --pair "2-3/8 DP 4.85,3-1/2 DP 9.50"
