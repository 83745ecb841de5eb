fit fit/small.yaml --synthesize $TMP/x.csv --noise 0x10
