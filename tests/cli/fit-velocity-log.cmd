fit fit/velocity.yaml --format csv
