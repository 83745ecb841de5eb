size ../../designs/c47-buildup.yaml --solve -o $TMP/s.xlsx
