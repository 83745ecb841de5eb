report ../../designs/c47-buildup.yaml --model fast -o $TMP/r.pdf
