log fit/small-log.csv
