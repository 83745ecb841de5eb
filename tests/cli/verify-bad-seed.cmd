verify sim/c47-lab.yaml --seed -1
