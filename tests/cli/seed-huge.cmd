simulate sim/stochastic.yaml --seed 99999999999999999999
