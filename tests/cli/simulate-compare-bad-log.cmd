simulate fit/small.yaml --compare fit/dup-time.csv
