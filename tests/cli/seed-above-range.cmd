simulate sim/stochastic.yaml --seed 2147483648
