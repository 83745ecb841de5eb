check ../../designs/c47-buildup.yaml --set 'lab.casing={od: 6.625 in, id: 5.921 in}'
