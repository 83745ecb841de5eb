drag ../../designs/c47-buildup.yaml --plane --compare --pipe '2-3/8 DP 4.85'
