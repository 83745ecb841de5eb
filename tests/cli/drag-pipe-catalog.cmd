drag ../../designs/c47-buildup.yaml --pipe '5 DP 19.50' --model chord
