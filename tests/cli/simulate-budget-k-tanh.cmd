simulate budget/k-tanh.yaml --stepper rk8pd
