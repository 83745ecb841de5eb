size ../../designs/c47-buildup.yaml --set 'lab.casing={od: [1], id: 5.921 in}'
