simulate fit/small.yaml --compare fit/small-log.csv
