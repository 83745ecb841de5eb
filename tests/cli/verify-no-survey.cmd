verify ../../designs/thesis-chain.yaml
