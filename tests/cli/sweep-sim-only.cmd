sweep sim/stochastic.yaml --vary simulation.damping=100,200
