drag ../../designs/c47-buildup.yaml --model chord --units field
