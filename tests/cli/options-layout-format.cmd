layout ../../designs/c47-buildup.yaml --format csv -o $TMP/l.pdf
