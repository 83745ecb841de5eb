broomstick ../../designs/c47-buildup.yaml --friction 0.25 --joint 1500m --format json --log broom/trip.csv
