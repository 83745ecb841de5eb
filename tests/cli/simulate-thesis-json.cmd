simulate ../../designs/thesis-chain.yaml --format json
