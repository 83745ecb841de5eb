fit fit/small.yaml --max-steps 100
