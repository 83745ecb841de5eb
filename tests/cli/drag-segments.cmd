drag ../../designs/c47-buildup.yaml --model discrete --segments 1 --pipe '2-3/8 DP 4.85'
