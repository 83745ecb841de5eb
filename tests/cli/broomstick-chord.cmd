broomstick ../../designs/c47-buildup.yaml --model chord
