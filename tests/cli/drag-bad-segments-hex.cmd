drag ../../designs/c47-buildup.yaml --segments 0x10
