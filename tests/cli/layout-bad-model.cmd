layout ../../designs/c47-buildup.yaml --model fast -o $TMP/l.pdf
