verify ../../designs/c47-buildup.yaml --units field
