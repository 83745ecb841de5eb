fit fit/small.yaml --static
