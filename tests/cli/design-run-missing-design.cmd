design no-such-design.yaml -o $TMP/out
