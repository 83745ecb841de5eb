broomstick ../../designs/c47-buildup.yaml --friction 0.1:0.4:0
