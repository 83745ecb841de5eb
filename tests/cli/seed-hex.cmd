simulate sim/stochastic.yaml --seed 0x10
