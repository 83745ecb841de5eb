check ../../designs/c47-buildup.yaml --units field
