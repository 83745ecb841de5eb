broomstick ../../designs/c47-buildup.yaml --log broom/bad-trip.csv
