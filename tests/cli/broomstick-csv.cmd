broomstick ../../designs/c47-buildup.yaml --friction 0.25 --joint 1000m --format csv --units field
