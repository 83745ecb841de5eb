design ../../designs/c47-buildup.yaml --pair "5 DP 19.50,2-7/8 DP 6.85" -o "$TMP/out"
