fit fit/small.yaml --format csv
