report ../../designs/c47-buildup.yaml --pair "2-3/8 DP 4.85" -o "$TMP/r.pdf"
