drag ../../designs/c47-buildup.yaml --model spline
