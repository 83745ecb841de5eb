broomstick ../../designs/c47-buildup.yaml --pipe '2-3/8 DP 4.58'
