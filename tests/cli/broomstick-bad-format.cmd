broomstick ../../designs/c47-buildup.yaml --format html
