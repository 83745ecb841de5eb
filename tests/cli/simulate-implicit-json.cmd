simulate ../../designs/thesis-chain.yaml --stepper implicit --format json
