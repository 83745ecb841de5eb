layout ../../designs/c47-buildup.yaml --units field -o $TMP/l.pdf
