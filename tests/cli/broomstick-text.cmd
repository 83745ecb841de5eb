broomstick ../../designs/c47-buildup.yaml --friction 0.2:0.3:0.05 --joint 500m
