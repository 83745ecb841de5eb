size ../../designs/c47-buildup.yaml --set 'lab.casing.id=4.892 mm'
