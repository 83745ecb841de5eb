report no-such-design.yaml -o $TMP/r.pdf
