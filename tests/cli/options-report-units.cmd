report ../../designs/c47-buildup.yaml --units field -o $TMP/r.pdf
