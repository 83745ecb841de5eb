simulate sim/continuous.yaml --stepper bsimp
