size ../../designs/c47-buildup.yaml --set lab.springs.rate.min=10 --set lab.springs.rate.max=5
