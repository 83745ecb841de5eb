simulate sim/stochastic.yaml --seed 1.5
