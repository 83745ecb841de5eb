fit fit/small.yaml --synthesize $TMP/x.csv --noise 1.5
