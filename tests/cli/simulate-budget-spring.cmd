simulate budget/spring.yaml --stepper rk8pd
